// The one table of a run's results. Each row is a field of a summary: its
// name, unit, meaning, and how to read it. The text and JSON summaries
// (summary_format.hpp), the sweep's CSV columns, rows and digest
// (core/study/sweep_csv.hpp), the Python module's sweep reader and
// docs/results.md (mmsim-headless results --markdown) all loop over these
// rows, so a new metric is one row plus the code that computes it
// (docs/adding-a-key.md, "Adding a result").
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/sim/run_monitor.hpp"

namespace mm {

// How a field's value is written.
enum class ResultKind : std::uint8_t {
  Flag,          // true/false in JSON, 1/0 in CSV, yes/no in text
  Count,         // a whole number
  Number,        // a real: 10 significant digits in JSON and CSV, 6 in text; NaN is null in JSON
  Label,         // one of a few names, read as its number: a string in JSON, text in CSV
  PerMode,       // one count per mode of kModeTable: {"e": N, ...} in JSON, NAME_e .. NAME_t in CSV
  PerGuarantee,  // one flag per guarantee with a column (kGuaranteeTable): NAME_rho, ... in CSV
  Breaches,      // the broken guarantees: an array in JSON, "broken" lines in text
  Robots,        // a run's robots, each by the robot table (kCsvEach columns, prefixed r0. ...)
};

// Which part of the run a field describes.
enum class ResultScope : std::uint8_t {
  Robot,      // one robot (RobotSummary)
  Run,        // the run of all robots (RunSummary)
  Transport,  // a cooperative transport's object (RunSummary::transport; absent without one)
};

// The outputs a field is written to, as bits. The text summaries are
// chosen by a row's `text` and `block` patterns instead.
enum ResultOutput : unsigned {
  kJson = 1u << 0,     // the JSON summary (and Python's Result.summary)
  kCsv = 1u << 1,      // a sweep's result columns: one robot's, or a transport run's
  kCsvEach = 1u << 2,  // a transport sweep's columns of each robot (r0.NAME, ...)
};

template <class Summary>
struct ResultField {
  const char* name;     // JSON key and CSV column ("max_jpinv_e")
  const char* unit;     // SI unit, "" for none
  const char* meaning;  // one sentence, for docs/results.md
  ResultScope scope;
  ResultKind kind;
  unsigned outputs;  // ResultOutput bits
  // The line in the text summary, "{}" standing for the value; nullptr: none.
  const char* text;
  // The line in a robot's block of a multi-robot text summary; nullptr: none.
  const char* block;
  // The value, read from a summary. `slot` is the mode (PerMode) or the
  // guarantee (PerGuarantee) and 0 otherwise; flags read 1 or 0, counts
  // read whole numbers.
  double (*read)(const Summary& s, int slot);
  // A text line of its own shape, written instead of `text`, with its
  // '\n'; "" writes nothing (a field that is there only sometimes).
  std::string (*line)(const Summary& s) = nullptr;
  // Label only: the name of a value read.
  const char* (*label)(int value) = nullptr;
};

// The name of the per-guarantee flags (viol_rho, ...), in the robot and run tables.
inline constexpr const char* kViolationFlags = "viol";

using RobotResultField = ResultField<RobotSummary>;
using RunResultField = ResultField<RunSummary>;

// A single robot's summary, in output order. A single-robot run writes
// these alone.
std::span<const RobotResultField> robot_result_fields();
// A run of several robots, or of one in a transport: the run's own fields,
// in output order, then its robots (the Robots row places them in the CSV;
// the JSON and text summaries list them last).
std::span<const RunResultField> run_result_fields();

// The CSV column names of a row (PerMode and PerGuarantee expand; Robots
// and Breaches have none of their own).
std::vector<std::string> result_columns(const char* name, ResultKind kind);

// The text of a Label field's value: its name, "" when its read is out of range.
template <class Summary>
std::string label_text(const ResultField<Summary>& f, const Summary& s) {
  return f.label ? f.label(static_cast<int>(f.read(s, 0))) : "";
}

}  // namespace mm

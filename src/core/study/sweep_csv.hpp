// The sweep's results file: two comment lines (the sweep's identity and the
// shard), a header, then one row per sample in index order. Columns in the
// docs/headless.md ("sweep").
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/study/sample_run.hpp"

namespace mm::study {

// The columns of a sweep's results: the --vary keys in order, and each
// robot's joints. One robot: drawn q0, heading and target, then its
// results. A transport: each robot's drawn q0, heading and platform
// position (r0.q0_1, ...), the run's convergence, each robot's intervals,
// worst values and flags (r0.intervals_e, ...), the flags for any robot,
// and the object's path_s, grasp stretch and error (docs/headless.md,
// "Columns").
struct CsvLayout {
  std::vector<std::string> vary_keys;
  std::vector<int> joints;  // per robot
  bool transport = false;
  // --compare KEY: after index, the columns sample (the drawn sample) and
  // KEY (the row's value, as text); "" without --compare.
  std::string compare_key;
};
CsvLayout csv_layout(const std::vector<std::string>& vary_keys, const RunSpec& base,
                     const std::string& compare_key = "");

std::string csv_header(const CsvLayout& layout);
// What each column of csv_header holds, for readers that type them (the
// Python module): "int" (index), "text" (status, reason, and the results
// table's Label fields) or "float" (every other: drawn values and results,
// empty where a rejected row has none).
std::vector<std::string> csv_column_types(const CsvLayout& layout);
// One line without its '\n'. Drawn values read back exactly; results have
// 10 significant digits; the reason is quoted.
std::string csv_row(const SampleResult& r, const CsvLayout& layout);

// The --compare column of a results file's header ("" for none): the one
// after "sample", which only a --compare sweep has.
std::string compare_column(const std::vector<std::string>& header);

// Splits one line into its fields (a field in double quotes may hold commas
// and "" for a quote).
std::vector<std::string> split_csv(std::string_view line);

// "# shard: I/M rows [first, last)"
std::string shard_line(long shard, long count, long first, long last);

// The fields of a row the summary needs, found by column name.
struct RowDigest {
  long index = 0;
  long sample = 0;            // the drawn sample: the sample column, else the index
  std::string compare_value;  // the --compare column's value, "" without one
  std::string status;         // ok, rejected or nonfinite
  bool converged = false;
  double t_converged = 0.0, final_error = 0.0;
  std::array<bool, kGuaranteeCount> broke{};  // by Guarantee; the flagged ones only (kGuaranteeTable's columns)
  std::string reason;
};
// Throws std::invalid_argument when a column is missing or a field is
// malformed. compare_key: the --compare column to read ("" for none).
RowDigest digest_row(const std::vector<std::string>& header, const std::vector<std::string>& fields,
                     const std::string& compare_key = "");

}  // namespace mm::study

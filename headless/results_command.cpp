// mmsim-headless results [--markdown]: the results table
// (core/sim/result_fields.hpp) as text, or as the Markdown of
// docs/results.md, which a test keeps in step with the table.
#include <iostream>
#include <span>
#include <sstream>
#include <string>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/sim/result_fields.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/input_error.hpp"

namespace mm::headless {

namespace {

const char* scope_name(ResultScope s) {
  switch (s) {
    case ResultScope::Robot:
      return "robot";
    case ResultScope::Run:
      return "run";
    case ResultScope::Transport:
      return "transport";
  }
  return "?";
}

// Where a field is written: "JSON, text, CSV".
template <class S>
std::string outputs_text(const ResultField<S>& f) {
  std::string out;
  const auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  add(f.outputs & kJson, "JSON");
  add(f.text || f.line || f.kind == ResultKind::Breaches, "text");
  add(f.outputs & kCsv, "CSV");
  add(f.outputs & kCsvEach, "CSV of each robot");
  return out;
}

// The field's name, and its CSV columns where they differ from it.
template <class S>
std::string name_cell(const ResultField<S>& f) {
  std::string out(1, '`');
  out += f.name;
  out += '`';
  const std::vector<std::string> columns = result_columns(f.name, f.kind);
  if (columns.size() > 1 || (columns.size() == 1 && columns.front() != f.name)) {
    out += " (";
    for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? ", `" : "`") + columns[i] + "`";
    out += ")";
  }
  return out;
}

template <class S>
void table_markdown(std::ostringstream& o, std::span<const ResultField<S>> fields) {
  o << "| field | unit | scope | written to | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const ResultField<S>& f : fields) {
    o << "| " << name_cell(f) << " | " << (*f.unit ? f.unit : "–") << " | " << scope_name(f.scope) << " | "
      << outputs_text(f) << " | " << f.meaning << " |\n";
  }
}

std::string markdown() {
  std::ostringstream o;
  o << "# Run results\n\n"
    << "Every field of a run's summary. Written by `mmsim-headless results --markdown`\n"
    << "from the results table (`src/core/sim/result_fields.cpp`), which the text and\n"
    << "JSON summaries (`run`, `--summary json`, Python's `Result.summary`), the sweep's\n"
    << "CSV columns ([headless.md](headless.md#columns)) and the sweep summary all read.\n"
    << "A test fails when this file is stale; do not edit it by hand. How to add a\n"
    << "field: [adding-a-key.md](adding-a-key.md#adding-a-result).\n\n"
    << "## One robot\n\n"
    << "A single-robot run's summary, and each robot's in a run of several (`robots` in\n"
    << "JSON, `robot I:` blocks in text, the `r0.` ... columns of a transport sweep).\n\n";
  table_markdown(o, robot_result_fields());
  o << "\n## A run of several robots\n\n"
    << "A cooperative or multi-robot run: the run's own fields, then each robot's as\n"
    << "above. Fields of scope `transport` are there only when the run carries an\n"
    << "object ([cooperative.md](cooperative.md)).\n\n";
  table_markdown(o, run_result_fields());
  return o.str();
}

template <class S>
void plain_rows(std::ostringstream& o, const char* heading, std::span<const ResultField<S>> fields) {
  o << heading << ":\n";
  for (const ResultField<S>& f : fields) {
    o << "  " << f.name << (*f.unit ? std::string(" [") + f.unit + "]" : "") << " (" << scope_name(f.scope) << "; "
      << outputs_text(f) << "): " << f.meaning << "\n";
  }
}

std::string plain() {
  std::ostringstream o;
  plain_rows(o, "one robot", robot_result_fields());
  plain_rows(o, "a run of several robots", run_result_fields());
  return o.str();
}

}  // namespace

int results_command(const std::vector<std::string>& args) {
  const Args a = parse_args(args, {}, {"markdown"});
  if (!a.scenario.empty()) throw InputError(a.scenario, "results takes no scenario: '" + a.scenario + "'");
  std::cout << (a.has("markdown") ? markdown() : plain());
  std::cout.flush();
  if (!std::cout) throw IoError("writing the results table to standard output failed");
  return 0;
}

}  // namespace mm::headless

// mmsim-headless keys [--markdown]: the parameter table
// (core/spec/param_table.hpp) as text, or as the Markdown of
// docs/parameters.md, which a test keeps in step with the table.
#include <iostream>
#include <sstream>
#include <string>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/spec/param_table.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/util/input_error.hpp"
#include "core/io/toml_reader.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::cli {

namespace {

// The default as the built-in scenario has it (paper_3r's file sets some
// keys; the rest are ControllerParams' and SimParams' own defaults).
std::string default_text(const ParamInfo& p, const Scenario& s) {
  if (p.type == ParamType::Flag) return s.controller.*p.controller_flag ? "true" : "false";
  if (p.type == ParamType::JointNumbers) return scenario_io::number_text(kDefaultJointRate) + " per joint";
  return scenario_io::number_text(p.value(s.controller, s.sim));
}

std::string rule_text(const ParamInfo& p) {
  return p.type == ParamType::Flag ? "true or false"
                                   : std::string(kParamNumberRule.substr(kParamNumberRule.find('>')));  // "> 0"
}

// A table cell: '|' would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string markdown(const Scenario& s) {
  std::ostringstream o;
  o << "# Controller and simulation keys\n\n"
    << "Written by `mmsim-headless keys --markdown` from the parameter table\n"
    << "(`src/core/spec/param_table.cpp`); a test fails when this file is\n"
    << "stale. Defaults are those of the built-in `paper_3r`. Every key can be\n"
    << "set in a scenario file, with `--set KEY=VALUE`, varied by a sweep's\n"
    << "`--vary KEY=LO:HI` (numbers), and, except `[sim]`, edited live in the\n"
    << "window's panel, where the tooltip shows the meaning below.\n"
    << "The load-time rules between keys (`rho' < rho` and the others) are in\n"
    << "[controller.md](controller.md#load-time-conditions).\n";
  ParamGroup group = ParamGroup::Sim;
  bool first = true;
  for (const ParamInfo& p : param_table()) {
    if (first || p.group != group) {
      group = p.group;
      first = false;
      o << "\n## " << group_name(group) << "\n\n"
        << "| key | symbol | unit | default | rule | meaning |\n"
        << "| --- | --- | --- | --- | --- | --- |\n";
    }
    o << "| `" << p.key() << "` | " << p.symbol << " | " << (p.unit.empty() ? "–" : std::string(p.unit)) << " | "
      << default_text(p, s) << " | " << rule_text(p) << " | " << cell(p.meaning) << " |\n";
  }
  return o.str();
}

std::string plain(const Scenario& s) {
  std::ostringstream o;
  for (const ParamInfo& p : param_table()) {
    o << p.key() << " (" << p.label << (p.unit.empty() ? "" : ", " + std::string(p.unit))
      << ") = " << default_text(p, s) << ", " << rule_text(p) << ": " << p.meaning << "\n";
  }
  return o.str();
}

}  // namespace

int keys_command(const std::vector<std::string>& args) {
  const Args a = parse_args(args, {}, {"markdown"});
  if (!a.scenario.empty()) throw InputError(a.scenario, "keys takes no scenario: '" + a.scenario + "'");
  const Scenario s = load_scenario_arg("", {}, DryRun::Skip);
  std::cout << (a.has("markdown") ? markdown(s) : plain(s));
  std::cout.flush();
  if (!std::cout) throw IoError("writing the keys to standard output failed");
  return 0;
}

}  // namespace mm::cli

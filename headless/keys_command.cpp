// mmsim-headless keys [--markdown]: the parameter table
// (core/spec/param_table.hpp) as text, or the whole key reference of a
// scenario file as the Markdown of docs/scenario-format.md (with the
// loader's key table, core/io/scenario_keys.hpp), which a test keeps in
// step with the tables.
#include <cctype>
#include <iostream>
#include <sstream>
#include <string>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/spec/param_table.hpp"
#include "core/io/scenario_keys.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/util/input_error.hpp"
#include "core/io/toml_reader.hpp"
#include "core/util/atomic_file.hpp"
#include "scene/notation.hpp"

namespace mm::headless {

namespace {

// A row's value in scenario s: "true", "1.2", "2 per joint".
std::string value_text(const ParamInfo& p, const Scenario& s) {
  if (p.type == ParamType::Flag) return s.controller.*p.controller_flag ? "true" : "false";
  if (p.type == ParamType::JointNumbers) {
    const VecQ& v = s.controller.*p.joint_numbers;
    const bool same = v.size() > 0 && v.maxCoeff() == v.minCoeff();
    return same ? scenario_io::number_text(v[0]) + " per joint" : "per joint";
  }
  return scenario_io::number_text(p.value(s.controller, s.sim));
}

// The built-in paper_3r without its [controller] and [sim] tables: what the
// loader gives a file that leaves every one of those keys out.
Scenario left_out_scenario() {
  std::string text;
  bool skipping = false;
  std::istringstream in{std::string(default_scenario_text())};
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.front() == '[') skipping = line == "[controller]" || line == "[sim]";
    if (!skipping) text += line + "\n";
  }
  return load_scenario_text(text, "<paper_3r without [controller] and [sim]>", {}, LoadFor::Check);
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

// One section of the loader's key table (core/io/scenario_keys.hpp).
void section_markdown(std::ostringstream& o, const scenario_io::KeySection& section) {
  o << "\n## " << section.heading << "\n\n"
    << section.intro << "\n\n"
    << "| key | value | default | meaning |\n"
    << "| --- | --- | --- | --- |\n";
  for (const scenario_io::ScenarioKey& k : section.keys) {
    o << "| `" << k.name << "` | " << cell(k.value) << " | " << cell(k.fallback) << " | " << cell(k.meaning) << " |\n";
  }
}

// GitHub's anchor of a heading: lower case, spaces to '-', and everything
// but ASCII letters, digits, '-' and '_' dropped ("p (19)–(22)" -> "p-1922").
// The docs test resolves every anchor, so a heading it misses fails there.
std::string heading_anchor(std::string_view heading) {
  std::string out;
  for (const char c : heading) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == ' ') {
      out += '-';
    } else if (std::isalnum(u) && u < 0x80) {
      out += static_cast<char>(std::tolower(u));
    } else if (c == '-' || c == '_') {
      out += c;
    }
  }
  return out;
}

// A row's meaning, and a link to the section of controller.md on it.
std::string meaning_cell(const ParamInfo& p) {
  std::string text = cell(p.meaning);
  if (!p.doc.empty()) text += " See [" + std::string(p.doc) + "](controller.md#" + heading_anchor(p.doc) + ").";
  return text;
}

// The rows of the parameter table in one section ("controller" or "sim"),
// a table per group.
void params_markdown(std::ostringstream& o, const Scenario& s, const Scenario& left_out, std::string_view section) {
  ParamGroup group = ParamGroup::Sim;
  bool first = true;
  for (const ParamInfo& p : param_table()) {
    if (p.section != section) continue;
    if (first || p.group != group) {
      group = p.group;
      first = false;
      o << "\n### " << group_name(group) << "\n\n"
        << "| key | symbol | unit | if left out | in paper_3r | rule | meaning |\n"
        << "| --- | --- | --- | --- | --- | --- | --- |\n";
    }
    // The notation of the panel, the overlay and the plots (εᵉ', not ε^e').
    o << "| `" << p.key() << "` | " << scene::superscripted(p.symbol) << " | "
      << (p.unit.empty() ? "–" : std::string(p.unit)) << " | " << value_text(p, left_out) << " | " << value_text(p, s)
      << " | " << rule_text(p) << " | " << meaning_cell(p) << " |\n";
  }
}

// docs/scenario-format.md: every key of a scenario file, the structural
// tables in the loader's order with [controller] and [sim] after [path].
std::string markdown(const Scenario& s, const Scenario& left_out) {
  std::ostringstream o;
  o << "# Scenario file keys\n\n"
    << "Every key a scenario file takes. Written by `mmsim-headless keys --markdown`\n"
    << "from the tables the loader itself checks keys against: the parameter table\n"
    << "(`src/core/spec/param_table.cpp`) for `[controller]` and `[sim]`, and\n"
    << "`src/core/io/scenario_keys.cpp` for the rest. A test fails when this file is\n"
    << "stale; do not edit it by hand. Any other key is refused, with the closest\n"
    << "valid key suggested. Every key can also be given with `--set KEY=VALUE`\n"
    << "(the joints count from 1, as q1 .. qn do: `joints.2.min` is q2's; every\n"
    << "other array counts from 0), and numbers can be varied by a sweep's\n"
    << "`--vary KEY=LO:HI`. An annotated example, and how paths, trees and the\n"
    << "rules between keys work: [scenarios.md](scenarios.md).\n";
  for (const scenario_io::KeySection& section : scenario_io::scenario_key_sections()) {
    section_markdown(o, section);
    if (section.id == "path.polyline") {
      o << "\n## [controller]\n\n"
        << "The controller's parameters, from the parameter table; in a cooperative file\n"
        << "each robot's, under `robots.I.controller`. \"If left out\" is what the loader\n"
        << "gives a file without the key; \"in paper_3r\" is the built-in scenario's. Each\n"
        << "is edited live in the window's panel, where the tooltip shows the meaning\n"
        << "below. The load-time rules between keys (`rho' < rho` and the others) are in\n"
        << "[controller.md](controller.md#load-time-conditions).\n";
      params_markdown(o, s, left_out, "controller");
      o << "\n## [sim]\n\n"
        << "The run: its step, its length and when it counts as converged; shared by every\n"
        << "robot of a cooperative file.\n";
      params_markdown(o, s, left_out, "sim");
    }
  }
  return o.str();
}

std::string plain(const Scenario& s, const Scenario& left_out) {
  std::ostringstream o;
  for (const ParamInfo& p : param_table()) {
    o << p.key() << " (" << p.label << (p.unit.empty() ? "" : ", " + std::string(p.unit))
      << ") = " << value_text(p, left_out) << " if left out (" << value_text(p, s) << " in paper_3r), " << rule_text(p)
      << ": " << p.meaning << "\n";
  }
  return o.str();
}

}  // namespace

int keys_command(const std::vector<std::string>& args) {
  const Args a = parse_args(args, {}, {"markdown"});
  if (!a.scenario.empty()) throw InputError(a.scenario, "keys takes no scenario: '" + a.scenario + "'");
  const Scenario s = load_scenario_arg("", {});
  const Scenario left_out = left_out_scenario();
  std::cout << (a.has("markdown") ? markdown(s, left_out) : plain(s, left_out));
  std::cout.flush();
  if (!std::cout) throw IoError("writing the keys to standard output failed");
  return 0;
}

}  // namespace mm::headless

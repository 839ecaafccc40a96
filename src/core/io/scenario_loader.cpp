#include "core/io/scenario_loader.hpp"
#include "core/io/scenario_document.hpp"

#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/control/conditions.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/util/input_error.hpp"
#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"
#include "core/io/toml_overrides.hpp"
#include "core/io/toml_path.hpp"
#include "core/io/toml_reader.hpp"
#include "core/io/toml_text_check.hpp"

namespace mm {

namespace {

using scenario_io::TableReader;

// Whether a condition's key pattern names an override's key: the same key,
// or "joints.X" for any "joints.N.X" (a rule on the whole q* or q0).
bool names(const std::string& pattern, const std::string& key) {
  if (pattern == key) return true;
  const std::string prefix = "joints.";
  if (pattern.rfind(prefix, 0) != 0 || key.rfind(prefix, 0) != 0) return false;
  const std::size_t dot = key.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size()) return false;
  for (std::size_t i = prefix.size(); i < dot; ++i) {
    if (key[i] < '0' || key[i] > '9') return false;
  }
  return pattern.substr(prefix.size()) == key.substr(dot + 1);
}

}  // namespace

std::string source_with_sets(const std::string& source, const std::vector<Override>& overrides) {
  if (overrides.empty()) return source;
  std::string where = source + " (with";
  for (const Override& o : overrides) where += " --set " + o.key + "=" + o.value;
  return where + ")";
}

std::string reported_key(const Condition& c, const std::vector<Override>& overrides) {
  // The last override wins, as it does for the value.
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    if (names(c.key, o->key)) return o->key;
    for (const std::string& r : c.related) {
      if (names(r, o->key)) return o->key;
    }
  }
  return c.key;
}

namespace {

// The load-time conditions (control/conditions.hpp): a failed error stops
// the load; a failed warning is kept in s.warnings for the front end.
void check_paper_conditions(const toml::table& doc, const std::vector<Override>& overrides, Scenario& s) {
  for (const Condition& c : check_conditions(s.robot, s.controller, s.initial, s.sim.dt, s.sim.duration)) {
    if (c.ok) continue;
    const std::string key = reported_key(c, overrides);
    const toml::node* where = scenario_io::find_nearest(doc, key);
    std::string message = scenario_io::node_location(where, s.source) + ": key '" + key + "': " + c.rule;
    if (!c.detail.empty()) message += " (" + c.detail + ")";
    if (c.severity == Severity::Error) {
      // For people: what it is about, and each key's value that passes.
      const auto written = [&](const std::string& k) { return scenario_io::find_exact(doc, k) != nullptr; };
      message += ". " + condition_advice(c, suggest_fixes(condition_inputs(s), c), written);
      throw InputError(key, message);
    }
    s.warnings.push_back(message);
  }
}

// The e law moves the EE at most v_e_max; a faster path leaves it behind.
void check_path_speed(const toml::table& doc, const Scenario& s) {
  if (s.path.kind == PathKind::SetPoint || s.path.speed < s.controller.v_e_max) return;
  const toml::node* where = scenario_io::find_nearest(doc, "path.speed");
  throw InputError("path.speed",
                   scenario_io::node_location(where, s.source) +
                       ": key 'path.speed' = " + scenario_io::number_text(s.path.speed) +
                       ": must be < controller.v_e_max = " + scenario_io::number_text(s.controller.v_e_max) +
                       " (the EE could not keep up with the path)");
}

Scenario build_scenario(const toml::table& doc, const std::string& source, const std::vector<Override>& overrides,
                        LoadFor load_for) {
  const TableReader root(doc, "", source);
  // A cooperative file (core/io/coop_loader.hpp) is not one robot's.
  if (root.has("robots")) {
    root.fail_key("robots",
                  "a cooperative scenario ([[robots]]) has several robots, and this reads one robot's "
                  "scenario; load it as a run (core/io/run_loader.hpp), as mmsim and mmsim-headless do");
  }
  // Every top-level key; a new section is one entry in scenario_keys.cpp plus its reader.
  root.check_keys(scenario_io::section_keys("top"));
  Scenario s;
  s.source = source;
  s.name = root.optional_string("name").value_or(std::filesystem::path(source).stem().string());
  scenario_io::read_platform(root, s);
  const scenario_io::JointRateLimits joint_rates = scenario_io::read_joints(root, s);
  scenario_io::read_constraints(root, s);
  scenario_io::read_ee(root, s);
  scenario_io::read_reference(root, s);
  scenario_io::read_controller(root, joint_rates, s);
  scenario_io::read_sim(root, s);
  scenario_io::read_world(root, s);
  scenario_io::read_push(root, s);
  check_path_speed(doc, s);
  if (load_for != LoadFor::Check) check_paper_conditions(doc, overrides, s);
  return s;
}

}  // namespace

Scenario scenario_io::load_scenario_document(const toml::table& doc, const std::string& source,
                                             const std::vector<Override>& overrides, LoadFor load_for) {
  return build_scenario(doc, source, overrides, load_for);
}

Scenario load_scenario_text(std::string_view text, const std::string& source, const std::vector<Override>& overrides,
                            LoadFor load_for) {
  toml::table doc = scenario_io::parse_document(text, source);
  scenario_io::apply_overrides(doc, overrides);
  return build_scenario(doc, source, overrides, load_for);
}

Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides, LoadFor load_for) {
  return load_scenario_text(scenario_io::read_text_file(path), path, overrides, load_for);
}

}  // namespace mm

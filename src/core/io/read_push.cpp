// [push]: which prop the EE pushes, to where, and how closely.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/scenario_keys.hpp"
#include "core/io/closest_key.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

// The index of the prop called name, or a message listing the names.
int find_prop(const TableReader& t, const std::string& name, const std::vector<PropSpec>& props) {
  std::vector<std::string_view> names;
  for (std::size_t i = 0; i < props.size(); ++i) {
    if (props[i].name == name) return static_cast<int>(i);
    if (!props[i].name.empty()) names.push_back(props[i].name);
  }
  if (names.empty()) t.fail_value("prop", "no [[props]] has a name; give the prop to push name = \"...\"");
  std::string rule = "no prop has this name; the named props are";
  for (std::size_t i = 0; i < names.size(); ++i) rule.append(i ? ", '" : " '").append(names[i]).append("'");
  if (const auto suggestion = closest_key(name, names)) rule += "; did you mean '" + *suggestion + "'?";
  t.fail_value("prop", rule);
}

}  // namespace

void read_push(const TableReader& root, Scenario& out) {
  const std::optional<TableReader> table = root.child("push");
  if (!table) return;
  const TableReader& t = *table;
  t.check_keys(section_keys("push"), "[push]");
  PushSpec& p = out.world.push;
  p.enabled = true;
  p.prop = find_prop(t, t.required_string("prop", "the name of the [[props]] entry to push"), out.world.props);
  if (!t.has("goal")) t.fail_key("goal", "missing; required: where the prop should go [x, y]");
  p.goal = to_vec2(*t.get("goal"), t.key_path("goal"), t.source());
  p.tolerance = t.positive("tolerance", p.tolerance);
  p.press = t.positive("press", p.press);
  // The push speed is about k_e * press; a harder push makes the prop
  // bounce off the EE (in obstacle_push, 0.15 m sends it away).
  if (p.press > 0.1) t.fail_value("press", "must be <= 0.1 m");
  p.target_speed = t.positive("target_speed", p.target_speed);
  // The task moves a set-point: a path would be overwritten at once.
  if (out.path.kind != PathKind::SetPoint) {
    root.fail_value("path", "[push] moves the EE's target itself: give [target] (its start) or nothing, not [path]");
  }
  // The target may move no faster than the e law can follow.
  if (p.target_speed >= out.controller.v_e_max) {
    t.fail_value("target_speed", "must be < controller.v_e_max = " + number_text(out.controller.v_e_max));
  }
}

}  // namespace mm::scenario_io

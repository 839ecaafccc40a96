#include <string_view>
#include <vector>

#include "core/spec/param_table.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

constexpr std::string_view kJointRateKey = "u_q_max";

// Every [controller] key, from the parameter table.
std::vector<std::string_view> controller_keys() {
  std::vector<std::string_view> keys;
  for (const ParamInfo& k : param_table()) {
    if (k.section == "controller") keys.push_back(k.name);
  }
  return keys;
}

// u_q_max: one number for every joint, or an array with one per joint
// (its elements named from 1, as the joints are: src/core/io/toml_path.hpp).
VecQ read_joint_rates(const TableReader& controller, int n) {
  const toml::node* node = controller.get(kJointRateKey);
  if (node == nullptr || !node->is_array()) {
    return VecQ::Constant(n, controller.positive(kJointRateKey, kDefaultJointRate));
  }
  const toml::array& array = *node->as_array();
  if (static_cast<int>(array.size()) != n) {
    controller.fail_value(kJointRateKey, "expected one number or one per joint (n = " + std::to_string(n) + ")");
  }
  VecQ rates(n);
  for (int i = 0; i < n; ++i) {
    const std::string key = controller.key_path(kJointRateKey) + "." + std::to_string(i + 1);
    const toml::node& element = *array.get(static_cast<std::size_t>(i));
    rates[i] = to_number(element, key, controller.source());
    if (rates[i] <= 0.0) fail_at(element, key, controller.source(), "must be > 0");
  }
  return rates;
}

}  // namespace

void read_controller(const TableReader& root, const JointRateLimits& joint_limits, Scenario& out) {
  const TableReader controller = root.child_or_empty("controller");
  controller.check_keys(controller_keys());
  ControllerParams& p = out.controller;
  for (const ParamInfo& k : param_table()) {
    if (k.section != "controller") continue;
    if (k.type == ParamType::Number) p.*k.controller_number = controller.positive(k.name, p.*k.controller_number);
    if (k.type == ParamType::Flag) p.*k.controller_flag = controller.boolean(k.name, p.*k.controller_flag);
    if (k.type == ParamType::JointNumbers) p.*k.joint_numbers = read_joint_rates(controller, out.robot.n);
  }
  // A joint's own u_q_max is the more specific setting, so it wins.
  for (int i = 0; i < out.robot.n; ++i) {
    const std::optional<double>& own = joint_limits[static_cast<std::size_t>(i)];
    if (own) p.u_q_max[i] = *own;
  }
}

}  // namespace mm::scenario_io

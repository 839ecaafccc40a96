#include <string_view>
#include <vector>

#include "core/scenario/sections.hpp"

namespace mm::scenario_io {

namespace {

// Every number under [controller] is a threshold, gain or bound that only
// makes sense > 0. Adding a key is one line in these tables.
struct NumberKey {
  std::string_view name;
  double ControllerParams::*field;
};

constexpr NumberKey kNumberKeys[] = {
    {"rho", &ControllerParams::rho},
    {"rho_switch", &ControllerParams::rho_switch},
    {"eps_e", &ControllerParams::eps_e},
    {"eps_e_switch", &ControllerParams::eps_e_switch},
    {"delta_m_switch", &ControllerParams::delta_m_switch},
    {"eps_m", &ControllerParams::eps_m},
    {"eps_m_switch", &ControllerParams::eps_m_switch},
    {"delta_p", &ControllerParams::delta_p},
    {"dtau_t", &ControllerParams::dtau_t},
    {"k_e", &ControllerParams::k_e},
    {"v_e_max", &ControllerParams::v_e_max},
    {"k_m", &ControllerParams::k_m},
    {"w_p", &ControllerParams::w_p},
    {"k_assist", &ControllerParams::k_assist},
    {"u_v_max", &ControllerParams::u_v_max},
    {"u_w_max", &ControllerParams::u_w_max},
};

struct BoolKey {
  std::string_view name;
  bool ControllerParams::*field;
};

constexpr BoolKey kBoolKeys[] = {
    {"platform_assist", &ControllerParams::platform_assist},
    {"predictive_switch", &ControllerParams::predictive_switch},
};

constexpr std::string_view kJointRateKey = "u_q_max";
constexpr double kDefaultJointRate = 2.0;  // U_qi [rad/s or m/s] when nothing is given

std::vector<std::string_view> controller_keys() {
  std::vector<std::string_view> keys;
  for (const NumberKey& k : kNumberKeys) keys.push_back(k.name);
  for (const BoolKey& k : kBoolKeys) keys.push_back(k.name);
  keys.push_back(kJointRateKey);
  return keys;
}

// u_q_max: one number for every joint, or an array with one per joint.
VecQ read_joint_rates(const TableReader& controller, int n) {
  const toml::node* node = controller.get(kJointRateKey);
  if (node == nullptr || !node->is_array()) {
    return VecQ::Constant(n, controller.positive(kJointRateKey, kDefaultJointRate));
  }
  const toml::array& array = *node->as_array();
  if (static_cast<int>(array.size()) != n) {
    controller.fail_value(kJointRateKey,
                          "expected one number or one per joint (n = " + std::to_string(n) + ")");
  }
  VecQ rates(n);
  for (int i = 0; i < n; ++i) {
    const std::string key = controller.key_path(kJointRateKey) + "." + std::to_string(i);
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
  for (const NumberKey& k : kNumberKeys) p.*k.field = controller.positive(k.name, p.*k.field);
  for (const BoolKey& k : kBoolKeys) p.*k.field = controller.boolean(k.name, p.*k.field);

  p.u_q_max = read_joint_rates(controller, out.robot.n);
  // A joint's own u_q_max is the more specific setting, so it wins.
  for (int i = 0; i < out.robot.n; ++i) {
    const std::optional<double>& own = joint_limits[static_cast<std::size_t>(i)];
    if (own) p.u_q_max[i] = *own;
  }
}

}  // namespace mm::scenario_io

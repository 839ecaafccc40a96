#include "support/edge_draw.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mm::testing {

// Eight joints, revolute and prismatic mixed; limits and q* set per draw.
namespace {
constexpr const char* kEightJoints = R"(name = "8-joint R/P mix"
[platform]
x = 0.0
y = 0.0
theta = 0.0
joint_offset = 0.1
[[joints]]
type = "revolute"
length = 0.3
q0 = 0.3
q_star = 0.3
[[joints]]
type = "revolute"
length = 0.3
min = -1.5
max = 1.5
q0 = 0.6
q_star = 0.6
[[joints]]
type = "prismatic"
length = 0.2
min = -0.2
max = 0.6
q0 = 0.2
q_star = 0.2
[[joints]]
type = "revolute"
length = 0.25
min = -1.5
max = 1.5
q0 = 0.5
q_star = 0.5
[[joints]]
type = "revolute"
length = 0.25
min = -1.5
max = 1.5
q0 = -0.4
q_star = -0.4
[[joints]]
type = "prismatic"
length = 0.15
min = -0.25
max = 0.55
q0 = 0.15
q_star = 0.15
[[joints]]
type = "revolute"
length = 0.2
min = -1.5
max = 1.5
q0 = 0.4
q_star = 0.4
[[joints]]
type = "revolute"
length = 0.2
min = -1.5
max = 1.5
q0 = 0.3
q_star = 0.3
[target]
x = 1.0
y = 1.0
)";

}  // namespace

Scenario base_of(const std::string& name) {
  if (name == "mix8") return load_scenario_text(kEightJoints, "<mix8>");
  return load_scenario_arg(name);
}

Scenario load_with(const std::string& name, const std::vector<Override>& sets, LoadFor load_for) {
  if (name == "mix8") return load_scenario_text(kEightJoints, "<mix8>", sets, load_for);
  return load_scenario_arg(name, sets, load_for);
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// One parameter set near the edges, as --set overrides on `base`.
std::vector<Override> draw_edge(const Scenario& base, std::mt19937_64& rng) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto log_uni = [&](double lo, double hi) { return std::exp(uni(std::log(lo), std::log(hi))); };
  std::vector<Override> s;
  const double dt = base.sim.dt;
  const double rho = uni(3.0, 8.0);
  s.push_back({"controller.rho", num(rho)});
  s.push_back({"controller.rho_switch", num(rho * uni(0.5, 0.999))});
  const double eps_e = uni(0.02, 0.1);
  s.push_back({"controller.eps_e", num(eps_e)});
  s.push_back({"controller.eps_e_switch", num(eps_e + log_uni(1e-3, 0.2))});
  s.push_back({"controller.dtau_t", num(std::max(dt, log_uni(dt, 0.4)))});
  s.push_back({"controller.delta_m_switch", num(uni(0.01, 0.2))});
  s.push_back({"controller.u_q_max", num(log_uni(0.5, 10.0))});
  s.push_back({"controller.v_e_max", num(uni(0.3, 2.5))});
  s.push_back({"controller.predictive_switch", uni(0, 1) < 0.5 ? "true" : "false"});
  // Ranges that hug q*: each limited joint gets [q* - a, q* + b].
  for (int i = 0; i < base.robot.n; ++i) {
    const Joint& j = base.robot.joints[i];
    if (!j.has_min() && !j.has_max()) continue;
    const double qs = base.controller.q_star[i];
    const double a = log_uni(0.12, 1.2), b = log_uni(0.12, 1.2);
    double lo = qs - a, hi = qs + b;
    if (j.type == JointType::Prismatic) lo = std::max(lo, -j.length);  // no negative link
    const std::string k = joint_key(i) + ".";
    s.push_back({k + "min", num(lo)});
    s.push_back({k + "max", num(hi)});
    // q0 inside, away from the limits by a little more than eps^e.
    const double m = std::min(0.5 * (hi - lo), eps_e + 0.02);
    s.push_back({k + "q0", num(uni(lo + m, hi - m))});
  }
  s.push_back({"platform.theta", num(uni(-3.14, 3.14))});
  s.push_back({"target.x", num(uni(-2.0, 2.0))});
  s.push_back({"target.y", num(uni(-2.0, 2.0))});
  return s;
}

}  // namespace mm::testing

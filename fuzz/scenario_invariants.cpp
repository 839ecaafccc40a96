#include "fuzz/scenario_invariants.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/sim/simulation.hpp"

namespace mm::fuzz {

namespace {

// Steps of the short run; 200 steps are 0.2 s at the usual dt, enough to
// leave the first mode's set-up and take the first integration steps.
constexpr int kProbeSteps = 200;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

template <class V>
bool finite(const V& v, int size) {
  if (v.size() != size) return false;
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

std::string check_numbers(const Scenario& s) {
  const Robot& r = s.robot;
  if (r.n < 1 || r.n > kMaxJoints) return "joint count " + std::to_string(r.n);
  if (!std::isfinite(r.joint_offset)) return "joint_offset";
  for (int i = 0; i < r.n; ++i) {
    const Joint& j = r.joints[static_cast<size_t>(i)];
    if (!std::isfinite(j.length) || std::isnan(j.min) || std::isnan(j.max)) {
      return "joint " + std::to_string(i) + " length or limits";
    }
    if (!(j.min < j.max)) return "joint " + std::to_string(i) + " min >= max";
  }
  if (r.A.cols() != (r.A.rows() > 0 ? r.n : r.A.cols()) || r.A.rows() != r.b.size()) {
    return "constraint sizes";
  }
  for (int k = 0; k < r.A.rows(); ++k) {
    if (!finite(r.A.row(k).transpose().eval(), r.n) || !std::isfinite(r.b[k])) return "constraints";
  }
  const State& q0 = s.initial;
  if (!std::isfinite(q0.x) || !std::isfinite(q0.y) || !std::isfinite(q0.theta) || !finite(q0.q, r.n)) {
    return "initial state";
  }
  const ControllerParams& c = s.controller;
  for (const double v : {c.rho, c.rho_switch, c.eps_e, c.eps_e_switch, c.delta_m_switch, c.eps_m, c.eps_m_switch,
                         c.delta_p, c.dtau_t, c.k_e, c.v_e_max, c.k_m, c.w_p, c.k_assist, c.u_v_max, c.u_w_max}) {
    if (!std::isfinite(v)) return "controller parameter";
  }
  if (!finite(c.u_q_max, r.n) || !finite(c.q_star, r.n)) return "u_q_max or q_star";
  const Path& p = s.path;
  if (!finite(p.target) || !finite(p.center) || !std::isfinite(p.radius) || !std::isfinite(p.start_angle) ||
      !std::isfinite(p.speed)) {
    return "path";
  }
  for (const Vec2& v : p.points) {
    if (!finite(v)) return "path point";
  }
  for (const double v : {s.sim.dt, s.sim.duration, s.sim.tolerance}) {
    if (!std::isfinite(v) || v <= 0) return "sim";
  }
  const BodySpec& b = s.body;
  for (const double v : {b.chassis_length, b.chassis_width, b.wheel_radius, b.wheel_width, b.link_width}) {
    if (!std::isfinite(v)) return "body outline";
  }
  for (const PropSpec& prop : s.world.props) {
    if (!finite(prop.size) || !finite(prop.position) || !std::isfinite(prop.radius) || !std::isfinite(prop.angle) ||
        !std::isfinite(prop.density) || !std::isfinite(prop.friction) || !std::isfinite(prop.damping)) {
      return "prop";
    }
  }
  for (const WallSpec& w : s.world.walls) {
    if (!finite(w.from) || !finite(w.to) || !finite(w.position) || !finite(w.size) || !std::isfinite(w.angle)) {
      return "wall";
    }
  }
  return "";
}

}  // namespace

std::string check_loaded_scenario(const Scenario& s) {
  std::string wrong = check_numbers(s);
  if (!wrong.empty()) return "non-finite or inconsistent " + wrong + " after validation";
  Simulation sim(s);
  for (int k = 0; k < kProbeSteps; ++k) {
    if (!sim.finite()) return "the state became non-finite at step " + std::to_string(k);
    sim.step();
  }
  return sim.finite() ? "" : "the state became non-finite at step " + std::to_string(kProbeSteps);
}

void report_bug(const std::string& what) {
  std::fprintf(stderr, "fuzz: BUG: %s\n", what.c_str());
  std::abort();
}

}  // namespace mm::fuzz

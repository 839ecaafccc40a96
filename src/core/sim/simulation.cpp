#include "core/sim/simulation.hpp"

#include <cmath>

#include "core/sim/integrator.hpp"

namespace mm {

Simulation::Simulation(const RobotSpec& robot, const Path& path, const SimParams& sim, const ReferenceSource* reference)
    : spec_(robot),
      path_(path),
      sim_(sim),
      reference_source_(reference),
      controller_(spec_.robot, spec_.controller, sim_.dt) {
  path_.prepare();
  reset();
}

void Simulation::reset() {
  state_ = spec_.initial;
  step_count_ = 0;
  s_ = 0.0;
  compute_kinematics(spec_.robot, state_, kin());
  ref_ = sample_reference(s_);
  controller_.reset(state_, kin(), ref_, path_.speed);  // the first mode
  // No previous step: predict the midpoint with the controls at t = 0.
  compute_controls(controller_.compute(state_, kin(), ref_, path_.speed, 0.0));
}

// Midpoint rule with a zero-order hold: the controls for the step are
// evaluated at the state half a step ahead, predicted with the previous
// step's controls (continuous, so off by O(dt) only), then held constant
// over the whole step and integrated exactly. The residual of (9) then
// averages out to third order per step, and the EE stays still in m and p
// to well under a micrometre over a stretch.
void Simulation::compute_controls(const Controls& predictor) {
  const double dt = sim_.dt;
  const double speed = path_.speed;
  ref_ = sample_reference(s_);
  State mid = state_;
  integrate_zoh(mid, predictor, 0.5 * dt, kin().heading);
  Kinematics kmid;
  compute_kinematics_near(spec_.robot, state_, kin(), mid, kmid, Scope::Laws);
  const RefSample ref_mid = sample_reference(s_ + 0.5 * dt * speed * controller_.path_rate());
  controls_ = controller_.compute(mid, kmid, ref_mid, speed, 0.5 * dt);
}

RefSample Simulation::sample_reference(double s) const {
  return reference_source_ ? reference_source_->sample(s) : sample_path(path_, s);
}

void Simulation::step() {
  advance();
  compute_controls(controls_);
}

void Simulation::advance() {
  const double dt = sim_.dt;
  // Remark 3: s advances only in e and the first half of e -> t.
  s_ += dt * path_.speed * controller_.path_rate();
  const State before = state_;
  const Kinematics& at_before = kin_buf_[cur_];
  cur_ ^= 1;
  integrate_zoh(state_, controls_, dt, at_before.heading);
  ++step_count_;
  // The headings are carried over from the last step by a short rotation
  // series, and recomputed from scratch every kFreshKinematicsEvery steps so
  // that rounding cannot accumulate (drift below 1e-13 m between refreshes).
  if (step_count_ % kFreshKinematicsEvery == 0) {
    compute_kinematics(spec_.robot, state_, kin());
  } else {
    compute_kinematics_near(spec_.robot, before, at_before, state_, kin());
  }
  controller_.update_mode(state_, kin(), controls_);
}

void Simulation::set_target(const Vec2& target) {
  path_.kind = PathKind::SetPoint;
  path_.target = target;
  compute_controls(controls_);
}

bool Simulation::finite() const {
  return std::isfinite(state_.x) && std::isfinite(state_.y) && std::isfinite(state_.theta) && state_.q.allFinite() &&
         std::isfinite(controls_.u_v) && std::isfinite(controls_.u_w) && controls_.u_q.allFinite();
}

void Simulation::replace(const RobotSpec& robot, const Path& path) {
  spec_ = robot;
  path_ = path;
  path_.prepare();
  const EDesiredHook hook = controller_.e_desired();
  controller_ = Controller(spec_.robot, spec_.controller, sim_.dt);
  controller_.set_e_desired(hook);
  reset();
}

void Simulation::set_joint_limits(const Robot& limits) {
  for (int i = 0; i < spec_.robot.n; ++i) {
    spec_.robot.joints[i].min = limits.joints[i].min;
    spec_.robot.joints[i].max = limits.joints[i].max;
  }
  spec_.robot.A = limits.A;
  spec_.robot.b = limits.b;
  compute_kinematics(spec_.robot, state_, kin());  // d(q, F^c) under the new limits
  compute_controls(controls_);
}

void Simulation::set_e_desired(const EDesiredHook& hook) {
  controller_.set_e_desired(hook);
  compute_controls(controls_);
}

void Simulation::set_controller_params(const ControllerParams& params) {
  spec_.controller = params;
  controller_.set_params(params);
  compute_controls(controls_);
}

}  // namespace mm

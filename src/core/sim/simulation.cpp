#include "core/sim/simulation.hpp"

#include "core/sim/integrator.hpp"

namespace mm {

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario), controller_(scenario_.robot, scenario_.controller, scenario_.sim.dt) {
  scenario_.path.prepare();
  reset();
}

void Simulation::reset() {
  state_ = scenario_.initial;
  step_count_ = 0;
  s_ = 0.0;
  compute_kinematics(scenario_.robot, state_, kin_);
  ref_ = sample_path(scenario_.path, s_);
  controller_.reset(state_, kin_, ref_, scenario_.path.speed);  // the first mode
  compute_controls();
}

// Midpoint rule with a zero-order hold: the controls for the step are
// evaluated at the predicted state half a step ahead, then held constant
// over the whole step and integrated exactly. The residual of (9) then
// averages out to O(dt^3) per step, so the EE drifts in m and p by
// integration error only (about 1e-9 m per second at dt = 1 ms).
void Simulation::compute_controls() {
  const double dt = scenario_.sim.dt;
  const double speed = scenario_.path.speed;
  ref_ = sample_path(scenario_.path, s_);
  const Controls u0 = controller_.compute(state_, kin_, ref_, speed, 0.0);
  State mid = state_;
  integrate_zoh(mid, u0, 0.5 * dt);
  Kinematics kmid;
  compute_kinematics(scenario_.robot, mid, kmid);
  const RefSample ref_mid =
      sample_path(scenario_.path, s_ + 0.5 * dt * speed * controller_.path_rate());
  controls_ = controller_.compute(mid, kmid, ref_mid, speed, 0.5 * dt);
}

void Simulation::step() {
  const double dt = scenario_.sim.dt;
  // Remark 3: s advances only in e and the first half of e -> t.
  s_ += dt * scenario_.path.speed * controller_.path_rate();
  integrate_zoh(state_, controls_, dt);
  ++step_count_;
  compute_kinematics(scenario_.robot, state_, kin_);
  controller_.update_mode(state_, kin_, controls_);
  compute_controls();
}

void Simulation::set_target(const Vec2& target) {
  scenario_.path.kind = PathKind::SetPoint;
  scenario_.path.target = target;
  compute_controls();
}

void Simulation::set_controller_params(const ControllerParams& params) {
  scenario_.controller = params;
  controller_.set_params(params);
  compute_controls();
}

}  // namespace mm

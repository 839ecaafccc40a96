// Fixed-step simulation of one mobile manipulator under the hybrid
// controller. At any time the object holds a coherent snapshot: the state at
// time(), its kinematics, the mode, and the controls that the next step will
// apply. The model is the truth; a Box2D world or a renderer only reads it.
#pragma once

#include "core/control/controller.hpp"
#include "core/spec/scenario.hpp"
#include "core/spec/sim_params.hpp"
#include "core/path/reference_source.hpp"

namespace mm {

class Simulation {
 public:
  // path: the robot's set-point or path. reference: where the EE goes at
  // each path parameter s, instead of path; not owned, must outlive the
  // Simulation (null: path itself). path.speed stays the rate ds/dt.
  Simulation(const RobotSpec& robot, const Path& path, const SimParams& sim,
             const ReferenceSource* reference = nullptr);
  // A single-robot scenario: its robot, path and clock.
  explicit Simulation(const Scenario& scenario) : Simulation(scenario, scenario.path, scenario.sim) {}
  Simulation(const Simulation&) = delete;  // the controller points into spec_
  Simulation& operator=(const Simulation&) = delete;

  // Integrates one step of sim.dt with the pending controls, then decides the
  // next mode and controls.
  void step();
  // step() in two phases, for several robots stepped in lockstep on one
  // path parameter (sim/run.hpp): advance() integrates and runs the
  // switching rules; between the two, cap_path_rate() may lower the path
  // rate of the coming step; prepare_controls() then computes its controls.
  void advance();
  void cap_path_rate(double cap) { controller_.cap_path_rate(cap); }
  void prepare_controls() { compute_controls(controls_); }
  // Back to the robot's initial state.
  void reset();

  double time() const { return step_count_ * sim_.dt; }
  long step_count() const { return step_count_; }
  // The robot as it runs now (live edits included), its set-point or path
  // (in a transport only its speed is read: sim/run.hpp), and the clock.
  const RobotSpec& robot_spec() const { return spec_; }
  const Path& path() const { return path_; }
  const SimParams& sim_params() const { return sim_; }
  const State& state() const { return state_; }
  const Kinematics& kinematics() const { return kin_buf_[cur_]; }
  const ModeState& mode() const { return controller_.mode(); }
  const Controller& controller() const { return controller_; }
  // The controls applied over the step that starts at time().
  const Controls& controls() const { return controls_; }
  // Path parameter s [m] (arc length) and the reference at it.
  double path_s() const { return s_; }
  const RefSample& reference() const { return ref_; }
  // The state and the pending controls are all finite numbers.
  bool finite() const;
  double tracking_error() const { return (ref_.p - kinematics().p_e).norm(); }

  // Live edits (the window): a new set-point or controller parameters. The
  // caller validates them first (check_conditions).
  void set_target(const Vec2& target);
  void set_controller_params(const ControllerParams& params);
  // The caller's desired EE velocity for e (control/e_law_hook.hpp); the
  // pending controls are computed again with it. reset() afterwards runs
  // the whole run with it, the first mode's choice included.
  void set_e_desired(const EDesiredHook& hook);
  // Starts over on another robot and path (the window's Open, reset to the
  // file), at t = 0; the clock stays.
  void replace(const RobotSpec& robot, const Path& path);
  // New joint limits and linear constraints (same joints otherwise). If q
  // is now outside F, e is left at once and m brings q back along the
  // straight line to q*, which the caller keeps feasible (fit_q_star_to_limits).
  void set_joint_limits(const Robot& limits);

  // The kinematics are computed from scratch on every step whose count is
  // a multiple of this, and carried over from the last step otherwise
  // (public: a sweep's early stop must see both kinds of step).
  static constexpr long kFreshKinematicsEvery = 256;

 private:
  // The controls for the step that starts now, in the current mode;
  // predictor: controls close to them, to find the step's midpoint.
  void compute_controls(const Controls& predictor);
  RefSample sample_reference(double s) const;

  RobotSpec spec_;
  Path path_;
  SimParams sim_;
  const ReferenceSource* reference_source_ = nullptr;
  Controller controller_;
  State state_;
  // Two buffers, so that a step computes the new kinematics from the last
  // ones without copying them: kin() is kin_buf_[cur_].
  std::array<Kinematics, 2> kin_buf_;
  int cur_ = 0;
  Kinematics& kin() { return kin_buf_[cur_]; }
  Controls controls_;
  RefSample ref_;
  double s_ = 0.0;
  long step_count_ = 0;
};

}  // namespace mm

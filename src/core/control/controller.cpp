#include "core/control/controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/transition.hpp"

namespace mm {

Controller::Controller(const Robot& robot, const ControllerParams& params, double dt)
    : robot_(&robot), dt_(dt), inv_dt_(1.0 / dt) {
  set_params(params);
}

void Controller::set_params(const ControllerParams& params) {
  params_ = params;
  guard_bounds_ = guard_bounds(params);
  const int old_half = half_steps_;
  half_steps_ = transition_half_steps(params.dtau_t, dt_);
  // A new dtau^t during t keeps the transition at the same fraction of its
  // length, so g does not jump.
  if (ms_.mode == Mode::T && half_steps_ != old_half) {
    ms_.t_step = static_cast<int>(std::lround(static_cast<double>(ms_.t_step) * half_steps_ / old_half));
  }
  // Body-frame EE offset at q*: the platform pose is the origin.
  State home;
  home.q = params.q_star;
  Kinematics k;
  compute_kinematics(*robot_, home, k);
  r_star_ = k.p_em;
}

void Controller::reset(const State& s, const Kinematics& k, const RefSample& ref, double path_speed) {
  ms_ = ModeState{};
  e_exit_ = EExit::None;
  steps_ = 0;
  // No step has been taken yet: measure the rates along the e command
  // instead, over one step (||J^+|| and d(q, F^c) depend on q only).
  const Controls u = e_law(law_input(s, k, 0.0), ref, path_speed, 1.0, r_star_);
  State ahead = s;
  ahead.q += dt_ * u.u_q;
  Kinematics ka;
  compute_kinematics(*robot_, ahead, ka);
  rates_.valid = true;
  rates_.sigma_min_sq = (ka.sigma_min_sq - k.sigma_min_sq) / dt_;
  rates_.qdot = u.u_q;
  if (!should_leave_e(*robot_, s, k, params_, rates_, dtau())) {
    ms_.mode = Mode::E;
  } else if (!platform_blocks_m(k, params_, 0.0, dtau())) {
    ms_.mode = Mode::M;
  } else {
    ms_.mode = Mode::P;
    ms_.p_dir = p_direction(k, s.q, params_, r_star_.x());
  }
  ms_.from = ms_.to = ms_.mode;
  ms_.p_exit = p_exit_threshold(k, params_);
  prev_sigma_min_sq_ = k.sigma_min_sq;
  prev_abs_align_ = std::abs(k.align);
  prev_was_e_ = ms_.mode == Mode::E;
  path_rate_ = ms_.mode == Mode::E ? 1.0 : 0.0;
}

void Controller::begin_transition(Mode from, Mode to, const State& s, const Kinematics& k) {
  ms_.mode = Mode::T;
  ms_.from = from;
  ms_.to = to;
  ms_.t_step = 0;
  if (to == Mode::P) ms_.p_dir = p_direction(k, s.q, params_, r_star_.x());
}

void Controller::update_mode(const State& s, const Kinematics& k, const Controls& last) {
  // Rates over the step just taken, meaningful only if it ran the e law.
  ++steps_;
  rates_.valid = prev_was_e_;
  rates_.sigma_min_sq = (k.sigma_min_sq - prev_sigma_min_sq_) * inv_dt_;
  rates_.qdot = last.u_q;
  prev_sigma_min_sq_ = k.sigma_min_sq;
  const double abs_align_rate = (std::abs(k.align) - prev_abs_align_) * inv_dt_;
  prev_abs_align_ = std::abs(k.align);

  switch (ms_.mode) {
    case Mode::T:
      // A mode lasts at least one step, so no second switch here.
      if (++ms_.t_step >= 2 * half_steps_) ms_.mode = ms_.from = ms_.to;
      break;
    case Mode::E:
      e_exit_ = e_exit_rule(*robot_, s, k, params_, rates_, dtau());
      if (e_exit_ != EExit::None) begin_transition(Mode::E, Mode::M, s, k);
      break;
    case Mode::M:
      if (reached_q_star(s.q, params_)) {
        begin_transition(Mode::M, Mode::E, s, k);
      } else if (platform_blocks_m(k, params_, abs_align_rate, dtau())) {
        begin_transition(Mode::M, Mode::P, s, k);
      }
      break;
    case Mode::P:
      ms_.p_exit = p_exit_threshold(k, params_);
      if (std::abs(k.align) >= ms_.p_exit) begin_transition(Mode::P, Mode::M, s, k);
      break;
  }
  prev_was_e_ = ms_.mode == Mode::E || (ms_.mode == Mode::T && ms_.to == Mode::E && ms_.t_step >= half_steps_);
  // From 1, the ramp down reaches 0 exactly when the first half of e -> t
  // ends, as g does; outside e it is 0 from then on.
  const double slope = 1.0 / half_steps_;
  path_rate_ = ms_.mode == Mode::E ? std::min(1.0, path_rate_ + slope) : std::max(0.0, path_rate_ - slope);
}

bool Controller::in_rho_guarantee() const {
  return ms_.mode == Mode::E || (ms_.mode == Mode::T && ms_.from == Mode::E && ms_.t_step <= half_steps_);
}

Controls Controller::law(Mode m, const State& s, const Kinematics& k, const RefSample& ref, double path_speed,
                         double ref_moving, double tau) const {
  const LawInput in = law_input(s, k, tau);
  switch (m) {
    case Mode::E:
      return e_law(in, ref, path_speed, ref_moving, r_star_);
    case Mode::M:
      return m_law(in);
    case Mode::P:
      return p_law(in, ms_.p_dir);
    case Mode::T:
      break;
  }
  return Controls::zero(robot_->n);
}

Controls Controller::compute(const State& s, const Kinematics& k, const RefSample& ref, double path_speed,
                             double tau) const {
  if (ms_.mode != Mode::T) return law(ms_.mode, s, k, ref, path_speed, path_rate_, tau);
  // (23): the previous law in the first half, the next law in the second,
  // both at the current state and scaled by g.
  const double elapsed = ms_.t_step * dt_ + tau;
  const bool first_half = elapsed < dtau();
  const Mode active = first_half ? ms_.from : ms_.to;
  const double g = transition_gain(elapsed, dtau());
  // The whole law is scaled by g, so its feed-forward is divided by g to
  // match the reference's speed path_rate * path_speed.
  const double ff = (active == Mode::E && g > 0.0) ? std::min(1.0, path_rate_ / g) : 0.0;
  Controls c = law(active, s, k, ref, path_speed, ff, tau);
  c.u_v *= g;
  c.u_w *= g;
  c.u_q *= g;
  return c;
}

}  // namespace mm

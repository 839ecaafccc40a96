// The hybrid controller: the mode machine of Fig. 3 plus the laws of each
// mode. It owns only the discrete state; the continuous state is the sim's.
#pragma once

#include "core/control/e_guard.hpp"
#include "core/control/e_law_hook.hpp"
#include "core/control/mode.hpp"
#include "core/control/params.hpp"
#include "core/control/mode_laws.hpp"
#include "core/control/switching.hpp"
#include "core/model/kinematics.hpp"
#include "core/path/reference.hpp"

namespace mm {

class Controller {
 public:
  Controller(const Robot& robot, const ControllerParams& params, double dt);

  // Chooses the first mode by the switching conditions (docs/controller.md, "Where mmsim departs": the first mode): e,
  // else m, else p. ref and path_speed: the reference at t = 0.
  void reset(const State& s, const Kinematics& k, const RefSample& ref, double path_speed);

  // The switching rules at the start of a step, at the state of that
  // instant; last: the controls applied over the step just taken.
  void update_mode(const State& s, const Kinematics& k, const Controls& last);

  // The command of the current mode at state s, tau [s] into the current
  // step (the sim evaluates it at the step's midpoint).
  Controls compute(const State& s, const Kinematics& k, const RefSample& ref, double path_speed, double tau) const;

  // ds/dt divided by the path speed over the current step (Remark 3): it
  // rises to 1 in e and falls to 0 in the first half of e -> t, with slope
  // at most 1 / dtau^t, and is 0 everywhere else. The ramp up after m -> t
  // -> e keeps the e law's feed-forward, and so the controls, continuous.
  double path_rate() const { return path_rate_; }
  // Lowers the rate of the current step to at most cap (robots sharing one
  // path parameter all take the smallest rate among them); the ramp then
  // carries on from the lowered value, so it stays Lipschitz.
  void cap_path_rate(double cap) { path_rate_ = path_rate_ < cap ? path_rate_ : cap; }

  // Replaces the parameters (live edits); the mode machine carries on.
  void set_params(const ControllerParams& params);
  // The caller's desired EE velocity for e (e_law_hook.hpp); a hook with a
  // null fn restores the built-in one. Takes effect at the next evaluation.
  void set_e_desired(const EDesiredHook& hook) { e_desired_ = hook; }
  const EDesiredHook& e_desired() const { return e_desired_; }

  const ModeState& mode() const { return ms_; }
  // The rule of (12) that ended the last e interval (None before any).
  EExit last_e_exit() const { return e_exit_; }
  const ControllerParams& params() const { return params_; }
  int half_steps() const { return half_steps_; }     // steps in one half of t
  double dtau() const { return half_steps_ * dt_; }  // effective dtau^t [s]
  // T of the e-law guard [s] (e_guard.hpp): half a transition plus a step,
  // the time the e law can run on after (12) is last found clear.
  double guard_horizon() const { return 0.5 * dtau() + dt_; }
  // True when (10) applies: in e, and in the first half of a t that left e.
  bool in_rho_guarantee() const;

 private:
  void begin_transition(Mode from, Mode to, const State& s, const Kinematics& k);
  Controls law(Mode m, const State& s, const Kinematics& k, const RefSample& ref, double path_speed, double path_rate,
               double tau) const;
  // The LawInput at s, tau [s] into the current step.
  LawInput law_input(const State& s, const Kinematics& k, double tau) const {
    LawInput in{*robot_, params_, s, k, guard_horizon(), e_desired_.fn ? &e_desired_ : nullptr, steps_ * dt_ + tau};
    in.guard_bounds = &guard_bounds_;
    return in;
  }

  const Robot* robot_;
  ControllerParams params_;
  GuardBounds guard_bounds_;  // guard_bounds(params_)
  double dt_;
  double inv_dt_;  // 1 / dt, to turn per-step changes into rates
  int half_steps_ = 1;
  Vec2 r_star_ = Vec2::Zero();  // body-frame p_em at q* [m]
  ModeState ms_;
  EExit e_exit_ = EExit::None;
  SwitchRates rates_;
  double prev_sigma_min_sq_ = 0.0;
  double prev_abs_align_ = 0.0;  // |align| at the last step [m]
  bool prev_was_e_ = false;      // the last step ran the e law at full gain
  double path_rate_ = 0.0;
  EDesiredHook e_desired_;
  long steps_ = 0;  // steps since reset(): the time the hook is told
};

}  // namespace mm

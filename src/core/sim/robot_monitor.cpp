#include "core/sim/robot_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/switching.hpp"

namespace mm {

namespace {
// The EE must hold still in m, p and in transitions between the two.
bool ee_held(const ModeState& m) {
  auto joint_space = [](Mode x) { return x == Mode::M || x == Mode::P; };
  return m.mode == Mode::T ? joint_space(m.from) && joint_space(m.to) : joint_space(m.mode);
}
}  // namespace

void RobotMonitor::breach(Guarantee g, double t, double value, bool larger_is_worse) {
  Breach& b = sum_.broken[static_cast<int>(g)];
  if (b.steps++ == 0) {
    b.t_first = t;
    b.worst = value;
  } else {
    b.worst = larger_is_worse ? std::max(b.worst, value) : std::min(b.worst, value);
  }
}

void RobotMonitor::dwell_edge(const Simulation& sim, Mode from, const ModeState& m) {
  const double t = sim.time();
  const double err = sim.tracking_error();
  const double dt = sim.sim_params().dt;
  if (m.mode == Mode::E) {
    // e begins; after m -> t -> e its length is bounded (conditions.hpp).
    e_start_t_ = t;
    e_start_err_ = err;
    e_after_m_ = from == Mode::T && before_t_ == Mode::M;
    if (e_after_m_) dwell_ = dwell_bound(sim.robot_spec().robot, sim.controller().params(), dt);
    return;
  }
  if (m.mode == Mode::T) before_t_ = from;
  if (from != Mode::E) return;
  // e ended (it hands to m through t).
  ++sum_.cycles;
  progress_sum_ += e_start_err_ - err;
  sum_.progress_per_e = progress_sum_ / sum_.cycles;
  if (!e_after_m_) return;
  const double length = t - e_start_t_;
  const EExit rule = sim.controller().last_e_exit();
  const bool by_distance = rule == EExit::Distance || rule == EExit::DistanceAhead;
  // A live edit during the interval voids the promise made at its start.
  const DwellBound now = dwell_bound(sim.robot_spec().robot, sim.controller().params(), dt);
  const bool same =
      now.distance == dwell_.distance && now.sigma == dwell_.sigma && now.sigma_ahead == dwell_.sigma_ahead;
  const double bound = by_distance ? dwell_.distance : rule == EExit::Sigma ? dwell_.sigma : dwell_.sigma_ahead;
  // A bound of one step or less is one the loader refuses (distance) or
  // warns about (sigma): it promises nothing.
  const bool promised = same && bound > dt;
  if (promised && length < bound - 1e-9 * std::max(1.0, bound)) breach(Guarantee::Dwell, t, length, false);
  if (std::isnan(sum_.shortest_e) || length < sum_.shortest_e) {
    sum_.shortest_e = length;
    sum_.shortest_e_rule = rule;
    sum_.shortest_e_bound = promised ? bound : std::numeric_limits<double>::quiet_NaN();
  }
}

void RobotMonitor::observe(const Simulation& sim) {
  const ModeState& m = sim.mode();
  const Kinematics& k = sim.kinematics();
  const ControllerParams& p = sim.controller().params();
  const double t = sim.time();
  if (!started_) {
    // The platform-assist condition (conditions.cpp): |align(q*)| > eps^m'.
    State home;
    home.q = p.q_star;
    Kinematics at_star;
    compute_kinematics(sim.robot_spec().robot, home, at_star);
    sum_.assist_possible = !p.platform_assist && std::abs(at_star.align) > p.eps_m_switch;
    e_start_t_ = t;  // the first interval, from q0 (not bounded)
    e_start_err_ = sim.tracking_error();
    before_t_ = m.mode;
  }
  if (started_ && m.mode != last_mode_) dwell_edge(sim, last_mode_, m);
  if (!started_ || m.mode != last_mode_) {
    ++sum_.intervals[static_cast<std::size_t>(mode_index(m.mode))];
    // The sequence: a t joins the mode before it to the one after it, by
    // an allowed pair (Fig. 3), and nothing else follows anything.
    if (started_) {
      const bool ok = m.mode == Mode::T ? m.from == last_mode_ && transition_allowed(m.from, m.to)
                                        : last_mode_ == Mode::T && m.mode == m.from;
      if (!ok) breach(Guarantee::Sequence, t, 0.0, true);
    }
  }
  started_ = true;
  last_mode_ = m.mode;

  const bool in_rho = sim.controller().in_rho_guarantee();
  if (in_rho) {
    const double jpinv = k.jpinv();
    sum_.max_jpinv_e = std::max(sum_.max_jpinv_e, jpinv);
    if (jpinv > p.rho) breach(Guarantee::Rho, t, jpinv, true);
  }
  sum_.min_d_feas = std::min(sum_.min_d_feas, k.d_feas);
  if (k.d_feas < p.eps_e) breach(Guarantee::EpsE, t, k.d_feas, false);

  // |align| >= eps^m where the m law divides by align: in m and in the
  // first half of m -> t -> p. The bound shrinks with eps^m' for a folded
  // arm (switching.hpp); below ||f|| = eps^m the folded-arm law, which
  // does not divide by align, takes over (docs/controller.md, "f = 0").
  const bool m_law_to_p = m.mode == Mode::M || (m.mode == Mode::T && m.from == Mode::M && m.to == Mode::P &&
                                                m.t_step < sim.controller().half_steps());
  if (m_law_to_p && ee_hold_weight(k, p) >= 1.0) {
    const double hard = p.eps_m * effective_eps_m_switch(k, p) / p.eps_m_switch;
    // Only a fall below the bound counts: m can begin below it (e -> t ->
    // m does not look at align), and then hands over to p at once.
    if (std::abs(k.align) < hard * (1.0 - 1e-9) && std::abs(k.align) < prev_abs_align_ - 1e-12) {
      breach(Guarantee::Align, t, std::abs(k.align), false);
    }
  }
  prev_abs_align_ = std::abs(k.align);

  // Each |u| / U only when some |u| > U: below every bound each quotient
  // is at most 1, so no breach, and the divisions are skipped (NaN takes
  // the long way, as before).
  const Controls& u = sim.controls();
  bool within = std::abs(u.u_v) <= p.u_v_max && std::abs(u.u_w) <= p.u_w_max;
  for (int i = 0; i < u.u_q.size(); ++i) within = within && std::abs(u.u_q[i]) <= p.u_q_max[i];
  if (!within) {
    double excess = std::max(std::abs(u.u_v) / p.u_v_max, std::abs(u.u_w) / p.u_w_max);
    for (int i = 0; i < u.u_q.size(); ++i) excess = std::max(excess, std::abs(u.u_q[i]) / p.u_q_max[i]);
    if (excess > 1.0 + 1e-9) breach(Guarantee::Bounds, t, excess, true);
  }

  if (ee_held(m)) {
    if (!in_still_) still_start_ = k.p_e;
    in_still_ = true;
    const double drift = (k.p_e - still_start_).norm();
    sum_.max_ee_drift_mp = std::max(sum_.max_ee_drift_mp, drift);
    if (drift > kEeHoldTolerance) breach(Guarantee::EeHold, t, drift, true);
  } else {
    in_still_ = false;
  }

  const double err = sim.tracking_error();
  if (m.mode == Mode::E && !sim.reference().finished) {
    if (err <= sim.sim_params().tolerance) on_path_ = true;
    if (on_path_) {
      ++sum_.track_steps_e;
      track_sum_sq_ += err * err;
      sum_.track_max_e = sum_.track_steps_e == 1 ? err : std::max(sum_.track_max_e, err);
      sum_.track_rms_e = std::sqrt(track_sum_sq_ / static_cast<double>(sum_.track_steps_e));
    }
  }
  const bool ok = m.mode == Mode::E && err <= sim.sim_params().tolerance;
  if (ok && !converged_now_) sum_.t_converged = sim.time();
  converged_now_ = ok;
  sum_.converged = ok;
  if (!ok) sum_.t_converged = std::numeric_limits<double>::quiet_NaN();
  sum_.final_error = err;
  sum_.steps = sim.step_count();
}

}  // namespace mm

#include "guarantee_checker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mm::testing {

namespace {
bool joint_space(Mode m) { return m == Mode::M || m == Mode::P; }

// The paper's allowed sequences (section IV-A), written out here rather
// than read from the controller's own table (control/mode.hpp).
bool allowed(Mode from, Mode to) {
  const char pair[3] = {mode_char(from), mode_char(to), '\0'};
  for (const char* ok : {"em", "me", "mp", "pm"}) {
    if (pair[0] == ok[0] && pair[1] == ok[1]) return true;
  }
  return false;
}

// d(q, F^c) from the limits and the rows of A q <= b, computed here rather
// than by the model's feasible_distance.
double distance_to_limits(const Robot& r, const VecQ& q) {
  double d = 1e300;
  for (int i = 0; i < r.n; ++i) {
    if (r.joints[i].has_min()) d = std::min(d, q[i] - r.joints[i].min);
    if (r.joints[i].has_max()) d = std::min(d, r.joints[i].max - q[i]);
  }
  for (int k = 0; k < r.num_constraints(); ++k) {
    double dot = 0.0, norm = 0.0;
    for (int j = 0; j < r.n; ++j) {
      dot += r.A(k, j) * q[j];
      norm += r.A(k, j) * r.A(k, j);
    }
    d = std::min(d, (r.b[k] - dot) / std::sqrt(norm));
  }
  return d;
}
}  // namespace

GuaranteeChecker::GuaranteeChecker(const RobotSpec& robot, const SimParams& sim) : robot_(robot), dt_(sim.dt) {
  const ControllerParams& p = robot.controller;
  const double u_max = std::max({p.u_v_max, p.u_w_max, p.u_q_max.maxCoeff()});
  const double half = std::max(1.0, std::round(p.dtau_t / sim.dt)) * sim.dt;
  jump_limit_ = 3.0 * u_max / half * sim.dt;
}

void GuaranteeChecker::fail(double t, std::string what) {
  if (violations_.size() < 1000) violations_.push_back({t, std::move(what)});
}

void GuaranteeChecker::observe(const Simulation& sim) {
  const ControllerParams& p = robot_.controller;
  const double t = sim.time();
  const double dt = dt_;
  const ModeState& ms = sim.mode();
  const Controls& u = sim.controls();
  Kinematics k;
  compute_kinematics(robot_.robot, sim.state(), k);
  auto num = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };

  // Mode sequence: only e->t->m, m->t->e, m->t->p, p->t->m; t lasts 2 dtau.
  if (first_ || ms.mode != last_mode_) {
    sequence.push_back(mode_char(ms.mode));
    if (!first_) {
      if (ms.mode == Mode::T) {
        if (ms.from != last_mode_)
          fail(t, "t from " + std::string(1, mode_char(ms.from)) + " after " + mode_char(last_mode_));
        if (!allowed(ms.from, ms.to)) {
          fail(t, std::string("transition ") + mode_char(ms.from) + "->" + mode_char(ms.to) + " not allowed");
        }
        t_from_ = ms.from;
        t_to_ = ms.to;
        t_start_ = t;
      } else if (last_mode_ != Mode::T) {
        fail(t, std::string("direct switch ") + mode_char(last_mode_) + "->" + mode_char(ms.mode));
      } else {
        if (ms.mode != t_to_)
          fail(t, "t announced " + std::string(1, mode_char(t_to_)) + ", went to " + mode_char(ms.mode));
        // t lasts 2 dtau^t rounded to whole steps (at least one each half).
        const double half = std::max(1.0, std::round(p.dtau_t / dt)) * dt;
        const double err = std::abs((t - t_start_) - 2 * half);
        max_transition_error = std::max(max_transition_error, err);
        if (err > dt * 0.5 + 1e-9) fail(t, "t lasted " + num(t - t_start_) + " s");
      }
    } else if (ms.mode == Mode::T) {
      fail(t, "run starts in t");
    }
  }

  // (10) in e and in the first half of a t that left e.
  const double half_t = std::max(1.0, std::round(p.dtau_t / dt)) * dt;
  const bool guarded =
      ms.mode == Mode::E || (ms.mode == Mode::T && t_from_ == Mode::E && t - t_start_ <= half_t + 1e-9);
  if (guarded) {
    max_jpinv_guarded = std::max(max_jpinv_guarded, k.jpinv());
    if (!(k.jpinv() <= p.rho)) fail(t, "(10): ||J^+|| = " + num(k.jpinv()) + " > rho");
  }

  // (11) at every step.
  const double d = distance_to_limits(robot_.robot, sim.state().q);
  min_d_feas = std::min(min_d_feas, d);
  if (!(d >= p.eps_e)) fail(t, "(11): d(q, F^c) = " + num(d) + " < eps_e");

  // EE still through every stretch of m, p and the transitions between them,
  // the folded arm (||f|| < eps^m) included.
  const bool still = ms.mode == Mode::T ? joint_space(ms.from) && joint_space(ms.to) : joint_space(ms.mode);
  if (still) {
    if (!still_) still_origin_ = k.p_e;
    const double drift = (k.p_e - still_origin_).norm();
    max_drift_mp = std::max(max_drift_mp, drift);
    if (drift > 1e-5) fail(t, "EE drifted " + num(drift) + " m in m/p");
    // Remark 3: the path parameter is frozen in m and p.
    if (still_ && sim.path_s() != last_s_) fail(t, "path parameter moved in m/p");
  }
  still_ = still;
  last_s_ = sim.path_s();

  // Input bounds (8) and continuity.
  if (!(std::abs(u.u_v) <= p.u_v_max + 1e-12)) fail(t, "|u_v| = " + num(u.u_v) + " > U_v");
  if (!(std::abs(u.u_w) <= p.u_w_max + 1e-12)) fail(t, "|u_w| = " + num(u.u_w) + " > U_w");
  for (int i = 0; i < u.u_q.size(); ++i) {
    if (!(std::abs(u.u_q[i]) <= p.u_q_max[i] + 1e-12)) fail(t, "|u_q" + std::to_string(i + 1) + "| > U_q");
  }
  if (!first_) {
    double jump = std::max(std::abs(u.u_v - last_u_.u_v), std::abs(u.u_w - last_u_.u_w));
    jump = std::max(jump, (u.u_q - last_u_.u_q).cwiseAbs().maxCoeff());
    max_jump = std::max(max_jump, jump);
    if (!(jump <= jump_limit_))
      fail(t, "controls jumped by " + num(jump) + " in one step in " + mode_char(ms.mode) + " (" + mode_char(ms.from) +
                  "->" + mode_char(ms.to) + ", t_step " + std::to_string(ms.t_step) + ", align " + num(k.align) + ")");
  }
  // Dwell in e, derived here from the model alone: m hands over within
  // delta^m' of q* and moves toward it; the second half of m -> t -> e
  // ramps the e law up (g rises from 0 to 1: an integral of h/2). So tau
  // into e every plane distance satisfies d_i >= d_i(q*) - delta^m' - (h/2
  // + tau) U_i. Checked at every state of an e interval after m; it is
  // the premise of the dwell bound T_min (docs/controller.md).
  if (!first_ && ms.mode != last_mode_) {
    if (ms.mode == Mode::T) before_t_ = last_mode_;
    if (ms.mode == Mode::E) {
      e_after_m_ = last_mode_ == Mode::T && before_t_ == Mode::M;
      e_start_ = t;
    } else if (last_mode_ == Mode::E && e_after_m_) {
      shortest_e_after_m = std::min(shortest_e_after_m, t - e_start_);
    }
  }
  if (ms.mode == Mode::E && e_after_m_) {
    const double tau = t - e_start_;
    const Robot& r = robot_.robot;
    const auto plane = [&](double now, double at_star, double speed) {
      const double margin = now - (at_star - p.delta_m_switch - (0.5 * half_t + tau) * speed);
      min_dwell_margin = std::min(min_dwell_margin, margin);
      if (margin < -1e-9) fail(t, "dwell: a limit plane fell faster than its speed bound allows after m");
    };
    for (int i = 0; i < r.n; ++i) {
      const double q = sim.state().q[i], qs = p.q_star[i];
      if (r.joints[i].has_min()) plane(q - r.joints[i].min, qs - r.joints[i].min, p.u_q_max[i]);
      if (r.joints[i].has_max()) plane(r.joints[i].max - q, r.joints[i].max - qs, p.u_q_max[i]);
    }
    for (int k = 0; k < r.num_constraints(); ++k) {
      double dot = 0.0, dot_star = 0.0, norm = 0.0, speed = 0.0;
      for (int j = 0; j < r.n; ++j) {
        dot += r.A(k, j) * sim.state().q[j];
        dot_star += r.A(k, j) * p.q_star[j];
        norm += r.A(k, j) * r.A(k, j);
        speed += std::abs(r.A(k, j)) * p.u_q_max[j];
      }
      norm = std::sqrt(norm);
      plane((r.b[k] - dot) / norm, (r.b[k] - dot_star) / norm, speed / norm);
    }
  }

  last_u_ = u;
  last_mode_ = ms.mode;
  first_ = false;
}

std::string GuaranteeChecker::report(size_t max_lines) const {
  std::ostringstream o;
  o << violations_.size() << " violation(s)";
  for (size_t i = 0; i < std::min(max_lines, violations_.size()); ++i) {
    o << "\n  t = " << violations_[i].t << ": " << violations_[i].what;
  }
  return o.str();
}

}  // namespace mm::testing

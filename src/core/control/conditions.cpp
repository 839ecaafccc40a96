#include "core/control/conditions.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/model/kinematics.hpp"

namespace mm {

namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

class Checklist {
 public:
  void add(std::string key, std::string rule, bool ok, std::string detail,
           Severity sev = Severity::Error) {
    out.push_back({std::move(key), std::move(rule), std::move(detail), ok, sev});
  }
  std::vector<Condition> out;
};

// The scenario key of what limits d(q, F^c) most: joints.N.<which> for a
// box limit (0-based N), constraints.A.K for a row of A q <= b.
std::string closest_limit_key(const Robot& robot, const VecQ& q, const char* which) {
  double best = std::numeric_limits<double>::infinity();
  std::string key = std::string("joints.") + which;
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    const double d = std::min(j.has_min() ? q[i] - j.min : best, j.has_max() ? j.max - q[i] : best);
    if (d < best) {
      best = d;
      key = "joints." + std::to_string(i) + "." + which;
    }
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double d = (robot.b[k] - robot.A.row(k).dot(q)) / robot.A.row(k).stableNorm();
    if (d < best) {
      best = d;
      key = "constraints.A." + std::to_string(k);
    }
  }
  return key;
}

Kinematics kinematics_at(const Robot& robot, const VecQ& q) {
  State s;
  s.q = q;
  Kinematics k;
  compute_kinematics(robot, s, k);
  return k;
}

}  // namespace

std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& p,
                                        const State& initial, double dt) {
  Checklist c;
  c.add("controller.rho_switch", "0 < rho' < rho", p.rho_switch > 0 && p.rho_switch < p.rho,
        "rho' = " + fmt(p.rho_switch) + ", rho = " + fmt(p.rho));
  c.add("controller.eps_e_switch", "0 < eps^e < eps^e'", p.eps_e > 0 && p.eps_e < p.eps_e_switch,
        "eps^e = " + fmt(p.eps_e) + ", eps^e' = " + fmt(p.eps_e_switch));
  c.add("controller.eps_m_switch", "0 < eps^m < eps^m' < delta^p",
        p.eps_m > 0 && p.eps_m < p.eps_m_switch && p.eps_m_switch < p.delta_p,
        "eps^m = " + fmt(p.eps_m) + ", eps^m' = " + fmt(p.eps_m_switch) +
            ", delta^p = " + fmt(p.delta_p));
  c.add("controller.delta_m_switch", "delta^m' > 0", p.delta_m_switch > 0,
        "delta^m' = " + fmt(p.delta_m_switch));
  c.add("controller.dtau_t", "dt <= dtau^t <= 1e6 dt (t lasts a whole number of steps)",
        p.dtau_t >= dt && p.dtau_t <= 1e6 * dt,
        "dtau^t = " + fmt(p.dtau_t) + " s, dt = " + fmt(dt) + " s");

  const Kinematics ks = kinematics_at(robot, p.q_star);
  const double d_star = ks.d_feas;
  c.add("joints.q_star", "||J^+(q*)|| < rho'", ks.jpinv() < p.rho_switch,
        "||J^+(q*)|| = " + fmt(ks.jpinv()) + ", rho' = " + fmt(p.rho_switch));
  c.add(closest_limit_key(robot, p.q_star, "q_star"), "d(q*, F^c) > eps^e'", d_star > p.eps_e_switch,
        "d(q*, F^c) = " + fmt(d_star) + ", eps^e' = " + fmt(p.eps_e_switch));
  // Dwell time in e (section IV-C): the whole ball B_delta^m'(q*) must be clear
  // of (12), or e is left at once after m -> t -> e.
  c.add("controller.delta_m_switch", "d(q*, F^c) - delta^m' > eps^e' (dwell time in e)",
        d_star - p.delta_m_switch > p.eps_e_switch,
        "d(q*, F^c) - delta^m' = " + fmt(d_star - p.delta_m_switch) + ", eps^e' = " +
            fmt(p.eps_e_switch),
        Severity::Warning);
  // NOTES 6: p can only reach |align| = ||f||.
  c.add("controller.delta_p", "delta^p < ||f(q*)|| (p exit reachable)", p.delta_p < ks.f_norm(),
        "delta^p = " + fmt(p.delta_p) + ", ||f(q*)|| = " + fmt(ks.f_norm()) +
            "; a reachable exit threshold is used instead",
        Severity::Warning);
  if (p.platform_assist) {
    c.add("controller.platform_assist", "|align(q*)| > eps^m' (platform-assist point off the axle)",
          std::abs(ks.align) > p.eps_m_switch,
          "|align(q*)| = " + fmt(std::abs(ks.align)) + ", eps^m' = " + fmt(p.eps_m_switch));
  }

  const double d0 = feasible_distance(robot, initial.q);
  const std::string q0_key = closest_limit_key(robot, initial.q, "q0");
  c.add(q0_key, "q0 in F (d(q0, F^c) >= 0)", d0 >= 0, "d(q0, F^c) = " + fmt(d0));
  c.add(q0_key, "d(q0, F^c) >= eps^e, so (11) holds from t = 0", d0 >= p.eps_e,
        "d(q0, F^c) = " + fmt(d0) + ", eps^e = " + fmt(p.eps_e), Severity::Warning);

  // The margin condition after (12), for the speed bounds in use: in the
  // first half of e -> t the joints move at most r = (dtau^t / 2) ||U_q||
  // (g ramps down linearly). It is sufficient, not necessary: with
  // predictive_switch the measured rates trigger the switch early enough.
  const double r = 0.5 * p.dtau_t * p.u_q_max.norm();
  const Severity margin_sev = p.predictive_switch ? Severity::Warning : Severity::Error;
  c.add("controller.eps_e_switch", "eps^e' - eps^e >= (dtau^t / 2) ||U_q|| (margin after (12))",
        p.eps_e_switch - p.eps_e >= r,
        "eps^e' - eps^e = " + fmt(p.eps_e_switch - p.eps_e) + ", (dtau^t / 2) ||U_q|| = " + fmt(r),
        margin_sev);
  // The same for (10): sigma_min is Lipschitz in q with L = n * reach (each
  // column of J, for a tree the mean of its tips' columns, moves at most
  // reach per unit of any joint), so
  // ||J^+|| <= rho on B_r(q) whenever 1/rho' - L r >= 1/rho.
  const double lip = robot.n * robot.reach();
  const double slack = 1.0 / p.rho_switch - lip * r;
  c.add("controller.rho_switch", "1/rho' - L_J (dtau^t / 2) ||U_q|| >= 1/rho (margin after (12))",
        slack >= 1.0 / p.rho,
        "1/rho' - L_J r = " + fmt(slack) + " with L_J = " + fmt(lip) + " m, 1/rho = " +
            fmt(1.0 / p.rho),
        margin_sev);
  return c.out;
}

}  // namespace mm

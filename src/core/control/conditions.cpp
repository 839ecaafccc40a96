#include "core/control/conditions.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/control/transition.hpp"
#include "core/model/kinematics.hpp"
#include "core/util/number_text.hpp"

namespace mm {

namespace {

std::string fmt(double v) { return number_text(v, NumberStyle::Digits6); }

// Longest transition the controller accepts [s]: 2 dtau^t above this is a
// typing error, not a controller.
constexpr double kMaxTransition = 10.0;

class Checklist {
 public:
  Condition& add(std::string key, std::vector<std::string> related, std::string rule, bool ok, std::string detail,
                 Severity sev = Severity::Error) {
    out.push_back({std::move(key), std::move(related), std::move(rule), std::move(detail), ok, sev, false});
    return out.back();
  }
  std::vector<Condition> out;
};

// What limits d(q, F^c) most, as scenario keys: joints.N.<which> for a box
// limit (0-based N), with joints.N.min and .max as related keys, or
// constraints.A.K for a row of A q <= b, with constraints.A and .b.
struct LimitKeys {
  std::string key;
  std::vector<std::string> related;
};

LimitKeys closest_limit(const Robot& robot, const VecQ& q, const char* which) {
  double best = std::numeric_limits<double>::infinity();
  LimitKeys out{std::string("joints.") + which, {}};
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    const double d = std::min(j.has_min() ? q[i] - j.min : best, j.has_max() ? j.max - q[i] : best);
    if (d < best) {
      best = d;
      const std::string base = "joints." + std::to_string(i) + ".";
      out = {base + which, {base + "min", base + "max"}};
    }
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double d = (robot.b[k] - robot.A.row(k).dot(q)) / robot.A.row(k).stableNorm();
    if (d < best) {
      best = d;
      out = {"constraints.A." + std::to_string(k), {"constraints.A", "constraints.b"}};
    }
  }
  return out;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Kinematics kinematics_at(const Robot& robot, const VecQ& q) {
  State s;
  s.q = q;
  Kinematics k;
  compute_kinematics(robot, s, k);
  return k;
}

// Largest |extension| of link i over its range [m] (+inf for an unlimited
// prismatic joint).
double max_extent(const Joint& j) {
  if (j.type == JointType::Revolute) return std::abs(j.length);
  return std::max(std::abs(j.length + j.min), std::abs(j.length + j.max));
}

}  // namespace

double sigma_min_lipschitz(const Robot& robot) {
  // ||J(q) - J(q')||_2 <= ||J(q) - J(q')||_F <= sqrt(sum_k L_k^2) ||q - q'||
  // with L_k >= ||dJ/dq_k||_F everywhere, and |sigma_min(J) - sigma_min(J')|
  // <= ||J - J'||_2 (Weyl). J is the w_t-weighted sum of each op tip's
  // chain Jacobian, so L_k <= sum_t w_t L_k(chain t); per chain, with R_i
  // the reach from joint i to the tip (docs/controller.md, "L_J"):
  //   revolute k:  (#revolute i <= k) R_k^2 + sum_{i > k} (R_i^2 or 1 if prismatic)
  //   prismatic k: #revolute i < k
  std::array<double, kMaxJoints> lk{};
  const std::uint32_t tips = robot.op_tips();
  const int m = std::popcount(tips);
  for (int t = 0; t < robot.n; ++t) {
    if (((tips >> t) & 1u) == 0) continue;
    std::array<int, kMaxJoints> chain{};
    int len = 0;
    for (int at = t; at >= 0; at = robot.parent[at]) chain[len++] = at;
    std::reverse(chain.begin(), chain.begin() + len);
    std::array<double, kMaxJoints> reach{};  // R at chain position c
    double acc = 0.0;
    for (int c = len - 1; c >= 0; --c) {
      acc += max_extent(robot.joints[chain[c]]);
      reach[c] = acc;
    }
    for (int c = 1; c < len; ++c) {  // joint 1 (c = 0) leaves sigma_min alone
      const bool revolute = robot.joints[chain[c]].type == JointType::Revolute;
      int revolute_before = 0;  // revolute joints at positions < c
      for (int i = 0; i < c; ++i) revolute_before += robot.joints[chain[i]].type == JointType::Revolute;
      double sq = 0.0;
      if (revolute) {
        sq = (revolute_before + 1) * reach[c] * reach[c];
        for (int i = c + 1; i < len; ++i) {
          sq += robot.joints[chain[i]].type == JointType::Revolute ? reach[i] * reach[i] : 1.0;
        }
      } else {
        sq = revolute_before;
      }
      lk[chain[c]] += std::sqrt(sq) / m;
    }
  }
  double sum = 0.0;
  for (int k = 0; k < robot.n; ++k) sum += lk[k] * lk[k];
  return std::sqrt(sum);
}

std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& p, const State& initial, double dt,
                                        double duration) {
  Checklist c;
  // --- Orderings of the thresholds (sections IV-B to IV-D) ---
  c.add("controller.rho_switch", {"controller.rho"}, "0 < rho' < rho", p.rho_switch > 0 && p.rho_switch < p.rho,
        "rho' = " + fmt(p.rho_switch) + ", rho = " + fmt(p.rho));
  c.add("controller.eps_e_switch", {"controller.eps_e"}, "0 < eps^e < eps^e'", p.eps_e > 0 && p.eps_e < p.eps_e_switch,
        "eps^e = " + fmt(p.eps_e) + ", eps^e' = " + fmt(p.eps_e_switch));
  c.add("controller.eps_m_switch", {"controller.eps_m", "controller.delta_p"}, "0 < eps^m < eps^m' < delta^p",
        p.eps_m > 0 && p.eps_m < p.eps_m_switch && p.eps_m_switch < p.delta_p,
        "eps^m = " + fmt(p.eps_m) + ", eps^m' = " + fmt(p.eps_m_switch) + ", delta^p = " + fmt(p.delta_p));
  c.add("controller.delta_m_switch", {}, "delta^m' > 0", p.delta_m_switch > 0, "delta^m' = " + fmt(p.delta_m_switch));
  // --- The transition's length ---
  c.add("controller.dtau_t", {"sim.dt"}, "dtau^t >= dt (t lasts a whole number of steps)", p.dtau_t >= dt,
        "dtau^t = " + fmt(p.dtau_t) + " s, dt = " + fmt(dt) + " s");
  c.add("controller.dtau_t", {}, "2 dtau^t <= " + fmt(kMaxTransition) + " s (a transition of at most 10 s)",
        2.0 * p.dtau_t <= kMaxTransition, "2 dtau^t = " + fmt(2.0 * p.dtau_t) + " s");
  c.add("controller.dtau_t", {"sim.duration"}, "2 dtau^t < sim.duration (a transition fits in the run)",
        2.0 * p.dtau_t < duration, "2 dtau^t = " + fmt(2.0 * p.dtau_t) + " s, duration = " + fmt(duration) + " s");

  // --- q* (section IV-C) ---
  const Kinematics ks = kinematics_at(robot, p.q_star);
  const double d_star = ks.d_feas;
  const LimitKeys star = closest_limit(robot, p.q_star, "q_star");
  c.add("joints.q_star", {"controller.rho_switch"}, "||J^+(q*)|| < rho'", ks.jpinv() < p.rho_switch,
        "||J^+(q*)|| = " + fmt(ks.jpinv()) + ", rho' = " + fmt(p.rho_switch));
  c.add(star.key, joined({"controller.eps_e_switch"}, star.related), "d(q*, F^c) > eps^e'", d_star > p.eps_e_switch,
        "d(q*, F^c) = " + fmt(d_star) + ", eps^e' = " + fmt(p.eps_e_switch));
  // p turns the platform with the arm fixed in the world, so |align| =
  // ||f|| |cos| <= ||f||: it can hand back to m only if ||f|| > eps^m'.
  c.add("joints.q_star", {"controller.eps_m_switch"}, "||f(q*)|| > eps^m' (p can reach its exit)",
        ks.f_norm() > p.eps_m_switch, "||f(q*)|| = " + fmt(ks.f_norm()) + " m, eps^m' = " + fmt(p.eps_m_switch) + " m");
  c.add("controller.delta_p", {"joints.q_star"}, "delta^p < ||f(q*)|| (p exit reachable)", p.delta_p < ks.f_norm(),
        "delta^p = " + fmt(p.delta_p) + ", ||f(q*)|| = " + fmt(ks.f_norm()) +
            "; p ends at a reachable threshold instead, between eps^m' and ||f||",
        Severity::Warning);
  if (p.platform_assist) {
    c.add("controller.platform_assist", {"joints.q_star"}, "|align(q*)| > eps^m' (platform-assist point off the axle)",
          std::abs(ks.align) > p.eps_m_switch,
          "|align(q*)| = " + fmt(std::abs(ks.align)) + ", eps^m' = " + fmt(p.eps_m_switch));
  }

  // --- Dwell time in e (section IV-C, with the true e-law travel) ---
  // m hands over within delta^m' of q* (it moves straight toward q*); the
  // second half of m -> t -> e and the first step of e then run the e law
  // for T_in = dtau^t / 2 + dt at full speed before (12) is first checked.
  // Each limit plane's distance is affine in q: it moves at most delta^m'
  // (1-Lipschitz) plus T_in times its own speed bound (U_qi for a box limit,
  // sum_j |A_kj| U_qj / ||A_k|| for a row of A). If every plane then still
  // clears eps^e', e lasts a positive time before (12) can fire on d.
  const double half = transition_half_steps(p.dtau_t, dt) * dt;  // effective dtau^t
  const double t_in = 0.5 * half + dt;
  double dwell_margin = std::numeric_limits<double>::infinity();
  const auto plane = [&](double dist, double speed) {
    dwell_margin = std::min(dwell_margin, dist - p.delta_m_switch - t_in * speed);
  };
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (j.has_min()) plane(p.q_star[i] - j.min, p.u_q_max[i]);
    if (j.has_max()) plane(j.max - p.q_star[i], p.u_q_max[i]);
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double norm = robot.A.row(k).stableNorm();
    plane((robot.b[k] - robot.A.row(k).dot(p.q_star)) / norm, robot.A.row(k).cwiseAbs().dot(p.u_q_max) / norm);
  }
  c.add(
      "controller.delta_m_switch",
      joined({star.key, "controller.eps_e_switch", "controller.dtau_t", "controller.u_q_max", "sim.dt"}, star.related),
      "min over limits of d_i(q*) - delta^m' - (dtau^t/2 + dt) U_i > eps^e' (dwell time in e)",
      dwell_margin > p.eps_e_switch,
      "min d_i(q*) - delta^m' - (dtau^t/2 + dt) U_i = " + fmt(dwell_margin) + ", eps^e' = " + fmt(p.eps_e_switch));
  // The same for sigma_min, which is L_J-Lipschitz, with the e law's joint
  // speed at most ||U_q|| and, without platform_assist, at most
  // v_e_max ||J^+|| <= v_e_max / sigma_low on the ball. Only sufficient: L_J
  // holds over the whole range and is several times the slope near a good
  // q*, so a failure is a warning (the guard keeps (10) either way; e may
  // then be left at its first check).
  const double lip = sigma_min_lipschitz(robot);
  const double sigma_star = std::sqrt(std::max(0.0, ks.sigma_min_sq));
  double speed = p.u_q_max.norm();
  double sigma_low = sigma_star - lip * (p.delta_m_switch + t_in * speed);
  if (!p.platform_assist && sigma_low > 0.0) {
    // On the smaller ball the bound sigma_low (of the larger one) still holds.
    speed = std::min(speed, p.v_e_max / sigma_low);
    sigma_low = sigma_star - lip * (p.delta_m_switch + t_in * speed);
  }
  c.add("controller.delta_m_switch",
        {"joints.q_star", "controller.rho_switch", "controller.dtau_t", "controller.u_q_max", "sim.dt"},
        "sigma_min(q*) - L_J (delta^m' + (dtau^t/2 + dt) v_q) > 1/rho' (dwell time in e)",
        sigma_low > 1.0 / p.rho_switch,
        "sigma_min(q*) - L_J radius = " + fmt(sigma_low) + " with L_J = " + fmt(lip) +
            " m, joint speed bound v_q = " + fmt(speed) + ", 1/rho' = " + fmt(1.0 / p.rho_switch),
        Severity::Warning);

  // --- q0 ---
  const double d0 = feasible_distance(robot, initial.q);
  const LimitKeys q0 = closest_limit(robot, initial.q, "q0");
  c.add(q0.key, q0.related, "q0 in F (d(q0, F^c) >= 0)", d0 >= 0, "d(q0, F^c) = " + fmt(d0)).about_q0 = true;
  c.add(q0.key, joined({"controller.eps_e"}, q0.related), "d(q0, F^c) >= eps^e, so (11) holds from t = 0",
        d0 >= p.eps_e, "d(q0, F^c) = " + fmt(d0) + ", eps^e = " + fmt(p.eps_e))
      .about_q0 = true;
  return c.out;
}

}  // namespace mm

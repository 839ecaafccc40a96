#include "core/control/conditions.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <functional>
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
  Condition& add(std::string id, std::string key, std::vector<std::string> related, std::string rule, bool ok,
                 std::string detail, Severity sev = Severity::Error) {
    Condition c;
    c.id = std::move(id);
    c.key = std::move(key);
    c.related = std::move(related);
    c.rule = std::move(rule);
    c.detail = std::move(detail);
    c.ok = ok;
    c.severity = sev;
    out.push_back(std::move(c));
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
  int joint = -1;  // the joint of a box limit, -1 for a row of A
  int row = -1;    // the row of A q <= b, -1 for a box limit
  bool at_max = false;
  double bound = 0.0;  // the limit's value (box) [rad or m]
};

LimitKeys closest_limit(const Robot& robot, const VecQ& q, const char* which) {
  double best = std::numeric_limits<double>::infinity();
  LimitKeys out{std::string("joints.") + which, {}};
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    const double to_min = j.has_min() ? q[i] - j.min : best, to_max = j.has_max() ? j.max - q[i] : best;
    const double d = std::min(to_min, to_max);
    if (d < best) {
      best = d;
      const std::string base = joint_key(i) + ".";
      out = {base + which, {base + "min", base + "max"}, i, -1, to_max < to_min, to_max < to_min ? j.max : j.min};
    }
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double d = (robot.b[k] - robot.A.row(k).dot(q)) / robot.A.row(k).stableNorm();
    if (d < best) {
      best = d;
      out = {"constraints.A." + std::to_string(k), {"constraints.A", "constraints.b"}, -1, k, false, robot.b[k]};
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

std::string limit_name(const Robot& robot, const LimitKeys& l) {
  if (l.joint < 0) return "row " + std::to_string(l.row + 1) + " of A q <= b (constraints)";
  return joint_name(robot, l.joint);
}

}  // namespace

std::string joint_name(const Robot& robot, int i) {
  return "joint " + std::to_string(i + 1) + " (" +
         (robot.joints[i].type == JointType::Revolute ? "revolute" : "prismatic") + ", " + joint_key(i) + ")";
}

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

DwellBound dwell_bound(const Robot& robot, const ControllerParams& p, double dt) {
  // m hands over within delta^m' of q* and moves straight toward q* in the
  // first half of m -> t -> e; the second half ramps the e law up, which
  // moves q by at most h/2 times the full speed (the integral of g). So T
  // into e, q has moved at most (h/2 + T) times the full speed from a
  // point within delta^m' of q* (docs/controller.md, "Dwell time in e").
  const double h = transition_half_steps(p.dtau_t, dt) * dt;  // effective dtau^t, also the predictive horizon
  DwellBound out;
  out.distance = std::numeric_limits<double>::infinity();
  out.plane_distance = std::numeric_limits<double>::infinity();  // no plane at all
  out.plane_speed = p.u_q_max.maxCoeff();
  out.plane_threshold = p.predictive_switch ? std::max(p.eps_e_switch, p.eps_e + h * out.plane_speed) : p.eps_e_switch;
  // Each limit plane's distance is affine in q (1-Lipschitz) and falls at
  // most at its speed bound U_i: it reaches the rule's threshold, eps^e'
  // or (predicted at most h U_i ahead) eps^e + h U_i, no sooner than this.
  const auto plane = [&](double dist, double speed, int joint, bool at_max, int row) {
    const double threshold = p.predictive_switch ? std::max(p.eps_e_switch, p.eps_e + h * speed) : p.eps_e_switch;
    const double t = (dist - p.delta_m_switch - threshold) / speed - 0.5 * h;
    if (t < out.distance) {
      out.distance = t;
      out.joint = joint;
      out.at_max = at_max;
      out.constraint = row;
      out.plane_distance = dist;
      out.plane_speed = speed;
      out.plane_threshold = threshold;
    }
  };
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (j.has_min()) plane(p.q_star[i] - j.min, p.u_q_max[i], i, false, -1);
    if (j.has_max()) plane(j.max - p.q_star[i], p.u_q_max[i], i, true, -1);
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double norm = robot.A.row(k).stableNorm();
    plane((robot.b[k] - robot.A.row(k).dot(p.q_star)) / norm, robot.A.row(k).cwiseAbs().dot(p.u_q_max) / norm, -1,
          false, k);
  }
  // sigma_min is L_J-Lipschitz in q. T into e, q lies within r(T) =
  // delta^m' + (h/2 + T) v of q*, with v = ||U_q||, and without
  // platform_assist at most v_e_max / sigma_low, sigma_low = sigma_min(q*)
  // - L_J r(T) the bound on the larger ball (on the smaller one it still
  // holds). The rule ||J^+|| >= rho' cannot fire while sigma_min(q*) - L_J
  // r > 1/rho'. The predicted rule extrapolates sigma^2 at its rate over the
  // last step, which falls at most 2 sigma L_J v + L_J^2 v^2 dt, over h: it
  // cannot fire while sigma > h L v + sqrt(h^2 L^2 v^2 + h L^2 v^2 dt +
  // 1/rho^2).
  const double lip = sigma_min_lipschitz(robot);
  const double sigma_star = std::sqrt(std::max(0.0, kinematics_at(robot, p.q_star).sigma_min_sq));
  const double full = p.u_q_max.norm();
  // clear(t, ahead): no rule of the group can fire t into e.
  const auto clear = [&](double t, bool ahead) {
    double v = full;
    const double sigma_low = sigma_star - lip * (p.delta_m_switch + (0.5 * h + t) * v);
    if (!p.platform_assist && sigma_low > 0.0) v = std::min(v, p.v_e_max / sigma_low);
    const double sigma = sigma_star - lip * (p.delta_m_switch + (0.5 * h + t) * v);
    if (!ahead) return sigma > 1.0 / p.rho_switch;
    const double lv = lip * v;
    return sigma > h * lv + std::sqrt(h * h * lv * lv + h * lv * lv * dt + 1.0 / (p.rho * p.rho));
  };
  // clear() holds on [0, T_min) and fails after: bisect for T_min.
  const auto first_fire = [&](bool ahead) {
    if (!std::isfinite(lip) || !clear(0.0, ahead)) return 0.0;
    double lo = 0.0, hi = 1.0;
    while (clear(hi, ahead) && hi < 1e6) hi *= 2.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (clear(mid, ahead) ? lo : hi) = mid;
    }
    return lo;
  };
  out.sigma = first_fire(false);
  out.sigma_ahead = p.predictive_switch ? first_fire(true) : 0.0;
  return out;
}

std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& p, const State& initial, double dt,
                                        double duration) {
  Checklist c;
  const auto said = [](Condition& x, std::string about, std::string meaning) {
    x.about = std::move(about);
    x.meaning = std::move(meaning);
  };
  // The rule's value against its bound: value < bound (below) or > bound.
  const auto measured = [](Condition& x, double value, double bound, bool below) {
    x.value = value;
    x.bound = bound;
    x.margin = below ? bound - value : value - bound;
    return std::ref(x);
  };
  // --- Orderings of the thresholds (sections IV-B to IV-D) ---
  said(
      measured(c.add("rho_order", "controller.rho_switch", {"controller.rho"}, "0 < rho' < rho",
                     p.rho_switch > 0 && p.rho_switch < p.rho, "rho' = " + fmt(p.rho_switch) + ", rho = " + fmt(p.rho)),
               p.rho_switch, p.rho, true),
      "the thresholds", "e must hand over to m (at rho') before ||J^+|| reaches its bound rho.");
  said(measured(c.add("eps_e_order", "controller.eps_e_switch", {"controller.eps_e"}, "0 < eps^e < eps^e'",
                      p.eps_e > 0 && p.eps_e < p.eps_e_switch,
                      "eps^e = " + fmt(p.eps_e) + ", eps^e' = " + fmt(p.eps_e_switch)),
                p.eps_e, p.eps_e_switch, true),
       "the thresholds", "e must hand over to m (at eps^e') before the joints come within eps^e of a limit.");
  said(c.add("eps_m_order", "controller.eps_m_switch", {"controller.eps_m", "controller.delta_p"},
             "0 < eps^m < eps^m' < delta^p", p.eps_m > 0 && p.eps_m < p.eps_m_switch && p.eps_m_switch < p.delta_p,
             "eps^m = " + fmt(p.eps_m) + ", eps^m' = " + fmt(p.eps_m_switch) + ", delta^p = " + fmt(p.delta_p)),
       "the thresholds", "m hands to p below eps^m', before |align| reaches eps^m, and p hands back above delta^p.");
  said(measured(c.add("delta_m_positive", "controller.delta_m_switch", {}, "delta^m' > 0", p.delta_m_switch > 0,
                      "delta^m' = " + fmt(p.delta_m_switch)),
                p.delta_m_switch, 0.0, false),
       "the thresholds", "m hands back to e within delta^m' of q*, which needs a ball of some size.");
  // --- The transition's length ---
  said(measured(c.add("dtau_dt", "controller.dtau_t", {"sim.dt"}, "dtau^t >= dt (t lasts a whole number of steps)",
                      p.dtau_t >= dt, "dtau^t = " + fmt(p.dtau_t) + " s, dt = " + fmt(dt) + " s"),
                p.dtau_t, dt, false),
       "the transition", "each half of a transition lasts at least one step.");
  said(measured(c.add("dtau_max", "controller.dtau_t", {},
                      "2 dtau^t <= " + fmt(kMaxTransition) + " s (a transition of at most 10 s)",
                      2.0 * p.dtau_t <= kMaxTransition, "2 dtau^t = " + fmt(2.0 * p.dtau_t) + " s"),
                2.0 * p.dtau_t, kMaxTransition, true),
       "the transition", "a transition longer than 10 s is a typing error, not a controller.");
  said(measured(c.add("dtau_run", "controller.dtau_t", {"sim.duration"},
                      "2 dtau^t < sim.duration (a transition fits in the run)", 2.0 * p.dtau_t < duration,
                      "2 dtau^t = " + fmt(2.0 * p.dtau_t) + " s, duration = " + fmt(duration) + " s"),
                2.0 * p.dtau_t, duration, true),
       "the transition", "a whole transition must fit in the run.");

  // --- q* (section IV-C) ---
  const Kinematics ks = kinematics_at(robot, p.q_star);
  const double d_star = ks.d_feas;
  const LimitKeys star = closest_limit(robot, p.q_star, "q_star");
  said(measured(c.add("q_star_jpinv", "joints.q_star", {"controller.rho_switch"}, "||J^+(q*)|| < rho'",
                      ks.jpinv() < p.rho_switch, "||J^+(q*)|| = " + fmt(ks.jpinv()) + ", rho' = " + fmt(p.rho_switch)),
                ks.jpinv(), p.rho_switch, true),
       "q*", "m brings the arm back to q*, so e must be allowed to run there: q* too near a singularity.");
  said(measured(
           c.add("q_star_limits", star.key, joined({"controller.eps_e_switch"}, star.related), "d(q*, F^c) > eps^e'",
                 d_star > p.eps_e_switch, "d(q*, F^c) = " + fmt(d_star) + ", eps^e' = " + fmt(p.eps_e_switch)),
           d_star, p.eps_e_switch, false),
       limit_name(robot, star),
       "q* is " + fmt(d_star) + " from its limit " + fmt(star.bound) +
           ", and e must be allowed to run at q*: it hands over " + fmt(p.eps_e_switch) + " from a limit.");
  // p turns the platform with the arm fixed in the world, so |align| =
  // ||f|| |cos| <= ||f||: it can hand back to m only if ||f|| > eps^m'.
  said(measured(c.add("q_star_f", "joints.q_star", {"controller.eps_m_switch"},
                      "||f(q*)|| > eps^m' (p can reach its exit)", ks.f_norm() > p.eps_m_switch,
                      "||f(q*)|| = " + fmt(ks.f_norm()) + " m, eps^m' = " + fmt(p.eps_m_switch) + " m"),
                ks.f_norm(), p.eps_m_switch, false),
       "q*", "at q* the EE is so near the first joint's axis that turning the platform in p could never end p.");
  said(measured(c.add("delta_p_reach", "controller.delta_p", {"joints.q_star"},
                      "delta^p < ||f(q*)|| (p exit reachable)", p.delta_p < ks.f_norm(),
                      "delta^p = " + fmt(p.delta_p) + ", ||f(q*)|| = " + fmt(ks.f_norm()) +
                          "; p ends at a reachable threshold instead, between eps^m' and ||f||",
                      Severity::Warning),
                p.delta_p, ks.f_norm(), true),
       "q*", "p cannot raise |align| to delta^p at q*, so it ends at a lower threshold it can reach.");
  if (p.platform_assist) {
    said(
        measured(c.add("assist_align", "controller.platform_assist", {"joints.q_star"},
                       "|align(q*)| > eps^m' (platform-assist point off the axle)", std::abs(ks.align) > p.eps_m_switch,
                       "|align(q*)| = " + fmt(std::abs(ks.align)) + ", eps^m' = " + fmt(p.eps_m_switch)),
                 std::abs(ks.align), p.eps_m_switch, false),
        "q*", "the platform assist steers the arm's shape at q* from the axle, which needs the EE off the axle line.");
  }

  // --- Dwell time in e (section IV-C, with the true e-law travel) ---
  // e must last more than its first step (dwell_bound, docs/controller.md,
  // "Dwell time in e").
  const DwellBound dwell = dwell_bound(robot, p, dt);
  const double half = transition_half_steps(p.dtau_t, dt) * dt;  // effective dtau^t
  const double t_in = 0.5 * half + dt;
  {
    LimitKeys plane;
    if (dwell.joint >= 0) {
      const std::string base = joint_key(dwell.joint) + ".";
      const Joint& j = robot.joints[dwell.joint];
      plane = {base + (dwell.at_max ? "max" : "min"),
               {base + "q_star", base + (dwell.at_max ? "min" : "max")},
               dwell.joint,
               -1,
               dwell.at_max,
               dwell.at_max ? j.max : j.min};
    } else if (dwell.constraint >= 0) {
      plane = {"constraints.A." + std::to_string(dwell.constraint),
               {"constraints.A", "constraints.b"},
               -1,
               dwell.constraint,
               false,
               robot.b[dwell.constraint]};
    } else {
      plane = star;
    }
    // The room e needs there to outlast one step.
    const double need = p.delta_m_switch + dwell.plane_threshold + t_in * dwell.plane_speed;
    said(measured(c.add("dwell_distance", "controller.delta_m_switch",
                        joined({plane.key, "controller.eps_e_switch", "controller.eps_e", "controller.dtau_t",
                                "controller.u_q_max", "controller.predictive_switch", "sim.dt"},
                               plane.related),
                        std::string("min over limits of d_i(q*) - delta^m' - (dtau^t/2 + dt) U_i > ") +
                            (p.predictive_switch ? "max(eps^e', eps^e + dtau^t U_i)" : "eps^e'") + " (dwell time in e)",
                        dwell.distance > dt,
                        "shortest e interval after m, by the distance rules: " + fmt(dwell.distance) +
                            " s, one step dt = " + fmt(dt) + " s"),
                  dwell.distance, dt, false),
         plane.joint >= 0 ? limit_name(robot, plane) : "q*",
         "q* is " + fmt(dwell.plane_distance) + " from its limit " + fmt(plane.bound) + ", and e needs more than " +
             fmt(need) +
             " there to last beyond its first step after m (dwell in e): m hands over within delta^m' of q*, the "
             "joint then runs at up to U_q, and e stops " +
             fmt(dwell.plane_threshold) + " from the limit.");
  }
  // The same for sigma_min, which is L_J-Lipschitz. Only sufficient: L_J
  // holds over the whole range and is several times the slope near a good
  // q*, so a failure is a warning (the guard keeps (10) either way; e may
  // then be left at its first check).
  said(measured(
           c.add("dwell_sigma", "controller.delta_m_switch",
                 {"joints.q_star", "controller.rho_switch", "controller.dtau_t", "controller.u_q_max", "sim.dt"},
                 "sigma_min(q*) - L_J (delta^m' + (dtau^t/2 + dt) v_q) > 1/rho' (dwell time in e)", dwell.sigma > dt,
                 "shortest e interval after m, by the sigma rule: " + fmt(dwell.sigma) +
                     " s (L_J = " + fmt(sigma_min_lipschitz(robot)) + " m, T_in = " + fmt(t_in) +
                     " s), one step dt = " + fmt(dt) + " s",
                 Severity::Warning),
           dwell.sigma, dt, false),
       "q*",
       "the bound on how fast ||J^+|| can grow near q* is too loose to promise that e outlasts its first step; "
       "the run keeps (10) either way.");

  // --- q0 ---
  const double d0 = feasible_distance(robot, initial.q);
  const LimitKeys q0 = closest_limit(robot, initial.q, "q0");
  Condition& in_f =
      c.add("q0_inside", q0.key, q0.related, "q0 in F (d(q0, F^c) >= 0)", d0 >= 0, "d(q0, F^c) = " + fmt(d0));
  in_f.about_q0 = true;
  measured(in_f, d0, 0.0, false);
  said(in_f, limit_name(robot, q0), "the arm starts outside its joint limits.");
  Condition& eps0 = c.add("q0_eps_e", q0.key, joined({"controller.eps_e"}, q0.related),
                          "d(q0, F^c) >= eps^e, so (11) holds from t = 0", d0 >= p.eps_e,
                          "d(q0, F^c) = " + fmt(d0) + ", eps^e = " + fmt(p.eps_e));
  eps0.about_q0 = true;
  measured(eps0, d0, p.eps_e, false);
  said(eps0, limit_name(robot, q0), "the arm starts within eps^e of a limit, so (11) would be broken from t = 0.");
  return c.out;
}

}  // namespace mm

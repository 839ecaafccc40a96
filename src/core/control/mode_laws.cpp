#include "core/control/mode_laws.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/control/e_guard.hpp"
#include "core/control/input_bounds.hpp"
#include "core/control/switching.hpp"

namespace mm {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

Vec2 saturate(const Vec2& v, double vmax) {
  const double n = v.norm();
  return n > vmax ? Vec2(v * (vmax / n)) : v;
}

// Platform-assist law: c = p_m + R r* is where the EE would be with the arm
// at q*. Moving c with the EE (feed-forward u_e) and toward it (gain
// k_assist) makes the platform carry the arm back toward the shape of q*.
// c is off the axle line (<e1, r*> = align(q*) != 0), so the unicycle can
// move it in any direction: solve u_v R e1 + u_w S R r* = c_dot.
void platform_assist(const LawInput& in, const Vec2& u_e, const Vec2& r_star, Controls& out) {
  const Kinematics& k = in.kin;
  const ControllerParams& p = in.params;
  const Vec2 r_world = r_star.x() * k.heading + r_star.y() * k.lateral;
  const Vec2 c = k.p_m + r_world;
  const Vec2 c_dot = u_e + p.k_assist * (k.p_e - c);
  const Vec2 a = k.heading, b = perp(r_world);
  const double det = cross(a, b);  // = r_star.x()
  if (std::abs(det) < 1e-9) return;
  double u_v = cross(c_dot, b) / det;
  double u_w = cross(a, c_dot) / det;
  // Leave half of each platform bound for the other modes' margins.
  double s = 1.0;
  if (std::abs(u_v) * s > 0.5 * p.u_v_max) s = 0.5 * p.u_v_max / std::abs(u_v);
  if (std::abs(u_w) * s > 0.5 * p.u_w_max) s = 0.5 * p.u_w_max / std::abs(u_w);
  out.u_v = s * u_v;
  out.u_w = s * u_w;
}

}  // namespace

VecQ joint_error_to_star(const VecQ& q, const VecQ& q_star) {
  VecQ e = q_star - q;
  e[0] = wrap_angle(e[0]);
  return e;
}

Controls e_law(const LawInput& in, const RefSample& ref, double path_speed, double path_rate, const Vec2& r_star) {
  const Kinematics& k = in.kin;
  const ControllerParams& p = in.params;
  Vec2 u_e;
  if (in.e_desired) {
    // The caller's law replaces the built-in desired velocity only; the
    // saturation and everything after it stay. A non-finite velocity would
    // pass saturate() (NaN compares false) into u_q: the EE holds instead.
    const Vec2 wanted = in.e_desired->fn(in.e_desired->context, EDesiredQuery{in.t, in.state, k, ref});
    u_e = wanted.allFinite() ? saturate(wanted, p.v_e_max) : Vec2::Zero();
  } else {
    const Vec2 feed_forward = (path_rate * path_speed) * ref.tangent;
    u_e = saturate(feed_forward + p.k_e * (ref.p - k.p_e), p.v_e_max);
  }

  Controls c = Controls::zero(in.robot.n);
  if (p.platform_assist) platform_assist(in, u_e, r_star, c);

  // J^+ w = J^T (J J^T)^{-1} w. The switching keeps ||J^+|| < rho here; at
  // a singularity (never reached in e: det = lambda_min lambda_max) hold the
  // joints instead.
  const Vec2 w = u_e - c.u_v * k.heading - c.u_w * perp(k.p_em);
  const double a = k.JJt(0, 0), b = k.JJt(0, 1), d = k.JJt(1, 1);
  const double det = a * d - b * b;
  if (det > 1e-12 * (a + d) * (a + d)) {
    const double inv_det = 1.0 / det;
    const Vec2 y((d * w.x() - b * w.y()) * inv_det, (a * w.y() - b * w.x()) * inv_det);
    c.u_q.noalias() = k.J.transpose() * y;
  }
  apply_input_bounds(c, p);
  if (in.guard_horizon > 0.0) {
    const double s = in.guard_bounds ? e_guard_scale(in.robot, *in.guard_bounds, in.state, k, c.u_q, in.guard_horizon)
                                     : e_guard_scale(in.robot, p, in.state, k, c.u_q, in.guard_horizon);
    c.u_v *= s;
    c.u_w *= s;
    c.u_q *= s;
  }
  return c;
}

namespace {

// The folded-arm law, for ||f|| < eps^m (docs/controller.md, "f = 0"). It
// holds the EE up to a cross-heading slip of at most 1.21 kFoldSlip while
// it turns the platform about p_j with the arm fixed in the world (p-style,
// so that the joints' unfolding velocity g comes to lie along the heading)
// and unfolds joints 2..n toward q* as fast as the hold allows:
//   EE velocity = v' R e1 + w' S f + beta g,
// with v' = u_v - d u_w the speed of p_j along the heading [m/s] and
// w' = u_w + u_q1 the arm's turn rate in the world [rad/s].
Controls folded_law(const LawInput& in, const VecQ& u0) {
  const Kinematics& k = in.kin;
  const ControllerParams& p = in.params;
  const double a = k.align;                     // <R e1, f> [m]
  const double lat = k.lateral.dot(k.f);        // <R e2, f> [m]
  const Vec2 g = k.J * u0 - u0[0] * perp(k.f);  // joints 2..n at u0 [m/s]
  const double across = k.lateral.dot(g), along = k.heading.dot(g);
  // The angle from the heading to g, modulo pi [rad]: a p-style turn at
  // w_t changes it at -w_t. Weighted by |g| so that it fades where there
  // is nothing to unfold along.
  const double psi = along == 0.0 ? (across > 0.0   ? kHalfPi
                                     : across < 0.0 ? -kHalfPi
                                                    : 0.0)
                                  : std::atan(across / along);
  const double w_max = p.w_p;
  const double w_t = w_max * std::clamp(psi / kFoldTurnAngle, -1.0, 1.0) *
                     std::min(1.0, std::hypot(across, along) / (w_max * p.eps_m));
  // w' can cancel a cross-heading speed of up to w_max |align|; beta slows
  // the unfolding to that, plus the slip that lets it leave f = 0. And
  // |align| grows at about the unfolding's speed along the heading, which
  // is capped at (|align| + mu) / dtau^t: without the cap the first bound
  // would let beta run from 0 to 1 within a few steps once g lies along
  // the heading, a jump in the controls.
  const double mu = kFoldSlip / w_max;  // [m]
  const double reach = std::abs(a) + mu;
  double beta = 1.0;
  if (std::abs(across) * beta > w_max * reach) beta = w_max * reach / std::abs(across);
  if (std::abs(along) * beta > reach / p.dtau_t) beta = reach / (p.dtau_t * std::abs(along));
  // w' = -beta across / align, softened below |align| ~ mu.
  const double w_arm = -beta * across * a / (a * a + mu * mu);
  const double v_j = w_arm * lat - beta * along;
  Controls c = Controls::zero(in.robot.n);
  c.u_q = beta * u0;
  c.u_q[0] = -w_t;
  c.u_w = w_t + w_arm;
  c.u_v = v_j + in.robot.joint_offset * c.u_w;
  return c;
}

}  // namespace

Controls m_law(const LawInput& in) {
  const Kinematics& k = in.kin;
  const ControllerParams& p = in.params;
  const VecQ u0 = p.k_m * joint_error_to_star(in.state.q, p.q_star);
  const double a = k.align;
  // h = weight of the EE-holding law of (18) (1 unless ||f|| < eps^m); the
  // folded-arm law has the rest. Both hold the EE, so their blend does.
  // h = 0 exactly when ||f|| = 0, and then (18) is not evaluated.
  const double h = ee_hold_weight(k, p);
  Controls c = Controls::zero(in.robot.n);
  if (h > 0.0) {
    // scale = s(align); inv = s(align) / align, finite at align = 0; eps > 0
    // here since ||f|| > 0.
    const double eps = effective_eps_m_switch(k, p);
    const double e2 = eps * eps;
    const double scale = std::abs(a) >= eps ? 1.0 : (a * a) / e2;
    const double inv = std::abs(a) >= eps ? 1.0 / a : a / e2;
    const Vec2 w = k.J * u0;
    c.u_q = (h * scale) * u0;
    c.u_v = -h * inv * k.p_em.dot(w);
    c.u_w = -h * inv * k.lateral.dot(w);
  }
  if (h < 1.0) {
    const Controls f = folded_law(in, u0);
    c.u_q += (1.0 - h) * f.u_q;
    c.u_v += (1.0 - h) * f.u_v;
    c.u_w += (1.0 - h) * f.u_w;
  }
  // The m-law guard (docs/controller.md, "The m-law guard"): d align/dt =
  // <R e1, J u_q> whatever the platform does, so scaling the whole command
  // keeps |align| above a barrier between eps^m and eps^m' (both shrunk for
  // a folded arm), as the e-law guard does for (10) and (11). It matters in
  // the first half of m -> t -> p, where m runs on past (17).
  if (in.guard_horizon > 0.0 && h >= 1.0) {
    const double eps = effective_eps_m_switch(k, p);
    const double hard = p.eps_m * eps / p.eps_m_switch;
    const double barrier = hard + kGuardFraction * (eps - hard);
    const double rate = (a >= 0.0 ? 1.0 : -1.0) * k.heading.dot(k.J * c.u_q);  // d|align|/dt
    // Unsoftened (eta = 0): the m law stays in m for as long as (17) lets
    // it, where a creep below the barrier would add up.
    if (rate < 0.0) {
      const double s = std::min(1.0, std::max(0.0, std::abs(a) - barrier) / (in.guard_horizon * -rate));
      c.u_q *= s;
      c.u_v *= s;
      c.u_w *= s;
    }
  }
  apply_input_bounds(c, p);
  return c;
}

Controls p_law(const LawInput& in, double dir) {
  Controls c = Controls::zero(in.robot.n);
  c.u_w = dir * in.params.w_p;
  c.u_v = in.robot.joint_offset * c.u_w;
  c.u_q[0] = -c.u_w;
  apply_input_bounds(c, in.params);
  return c;
}

}  // namespace mm

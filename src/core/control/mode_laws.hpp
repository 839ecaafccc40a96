// The control law of each mode, evaluated at one state. Each returns a
// command that already respects the input bounds (8).
#pragma once

#include "core/control/e_law_hook.hpp"
#include "core/control/params.hpp"
#include "core/model/kinematics.hpp"
#include "core/model/robot.hpp"
#include "core/path/reference.hpp"

namespace mm {

struct GuardBounds;  // e_guard.hpp

struct LawInput {
  const Robot& robot;
  const ControllerParams& params;
  const State& state;
  const Kinematics& kin;
  // T [s] of the e-law guard (e_guard.hpp); 0: no guard (unit tests of the
  // bare law).
  double guard_horizon = 0.0;
  // The caller's desired EE velocity for e (e_law_hook.hpp), or null for
  // the built-in one; t: the time of `state` [s], passed to it.
  const EDesiredHook* e_desired = nullptr;
  double t = 0.0;
  // The guard's constants for `params` (guard_bounds(params)), or null to
  // compute them in each evaluation.
  const GuardBounds* guard_bounds = nullptr;
};

// e (13): u_q = J^+ (u_e - u_v R e1 - u_w S p_em), so that p_e' = u_e, with
//   u_e = sat(path_rate * speed * tangent + k_e (p_ref - p_e), v_e_max),
// or u_e = sat(w, v_e_max) with w from in.e_desired when it is set.
// path_rate is ds/dt over the path speed (1 in e, g in the first half of
// e -> t, 0 when s is frozen). u_v = u_w = 0 unless platform_assist.
// r_star: body-frame p_em at q* (for platform_assist). With
// in.guard_horizon > 0 the command is then scaled by the guard (e_guard.hpp).
Controls e_law(const LawInput& in, const RefSample& ref, double path_speed, double path_rate, const Vec2& r_star);

// m: u_q = s(align) k_m (q* - q) with q1 wrapped, and (u_v, u_w) solving (9)
// with u_e = 0 (docs/controller.md, "m (18), with the sign corrected"): u_v = -<p_em, J u_q> / align, u_w = -<R e2, J
// u_q> / align. s(align) = min(1, (align / eps^m')^2) keeps u_v, u_w bounded and continuous through align = 0
// (docs/controller.md, "m (18)") and the EE exactly still. It is 1 wherever m itself runs (|align| > eps^m', else m
// hands over to p); below eps^m' (transitions only) it ramps the law down with a slope of at most 1 / eps^m'^2, which
// keeps the controls' rate of change moderate. Below ||f|| = eps^m, where p cannot raise |align|, it blends into the
// folded-arm law (docs/controller.md, "f = 0"), which turns the platform and unfolds the arm with the EE held.
Controls m_law(const LawInput& in);

// The folded-arm law's two constants (docs/controller.md, "f = 0").
// kFoldTurnAngle [rad]: below this angle between the arm's unfolding velocity
// and the heading (modulo pi) the platform's turn slows in proportion.
inline constexpr double kFoldTurnAngle = 0.1;
// kFoldSlip [m/s]: the cross-heading EE speed the law allows itself so that
// it can leave f = 0 at all; the EE's speed in m stays below 1.21 kFoldSlip.
inline constexpr double kFoldSlip = 1e-9;

// p (19)-(22): u_w = dir * w_p, u_v = d u_w keeps p_j still, u_q1 = -u_w keeps
// the arm fixed in the world, the other joints hold.
Controls p_law(const LawInput& in, double dir);

// q* - q with only q1 wrapped (docs/controller.md, "Where mmsim departs": only q1 wraps).
VecQ joint_error_to_star(const VecQ& q, const VecQ& q_star);

}  // namespace mm

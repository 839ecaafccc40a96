// The e-law guard: a barrier that keeps (10) and (11) by construction
// (docs/controller.md, "The e-law guard"). The e law also runs where (12)
// is not checked: in the second half of m -> t -> e, in the first step of
// e, and in the first half of e -> t. The guard scales the e command
// uniformly by a factor s in [0, 1] so that each guarded quantity h with
// its barrier b never falls faster than
//     dh/dt >= -(h - b) / T,
// so h - b can only decay exponentially, and never reaches 0, whatever the
// parameters. The quantities: sigma_min^2 of J against a barrier between
// 1/rho^2 and 1/rho'^2, and the distance to each joint limit and each row
// of A q <= b against one between eps^e and eps^e'. Uniform scaling keeps
// the EE's direction of motion, as the input bounds do (input_bounds.hpp).
#pragma once

#include "core/control/params.hpp"
#include "core/model/kinematics.hpp"
#include "core/model/robot.hpp"

namespace mm {

// Where the barriers sit between the hard bounds and the switching
// thresholds: b = hard + kGuardFraction (switch - hard). Below the
// switching threshold, so (12) still fires; above the hard bound by a
// margin that covers the sampling error of a step.
inline constexpr double kGuardFraction = 0.1;

// sigma_min^2 barrier [m^2] and d(q, F^c) barrier [rad or m].
double guard_sigma_sq_bound(const ControllerParams& p);
double guard_distance_bound(const ControllerParams& p);

// The factor in [0, 1] for joint rates u_q at configuration q (kinematics
// k at q; k.JJt must be set). horizon: T [s], > 0.
double e_guard_scale(const Robot& robot, const ControllerParams& p, const State& s,
                     const Kinematics& k, const VecQ& u_q, double horizon);

}  // namespace mm

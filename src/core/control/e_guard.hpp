// The e-law guard: a barrier that keeps (10) and (11) by construction
// (docs/controller.md, "The e-law guard"). The e law also runs where (12)
// is not checked: in the second half of m -> t -> e, in the first step of
// e, and in the first half of e -> t. The guard scales the e command
// uniformly by a factor s in [0, 1] so that each guarded quantity h with
// its barrier b never falls faster than
//     dh/dt >= -(h - b + eta) / T,
// so h - b only decays exponentially, and below b it creeps at eta / T at
// most: within the e law's committed time it cannot reach the hard bound,
// whatever the parameters (docs/controller.md derives it). The quantities: sigma_min^2 of J against a barrier between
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
// The softening eta of the factor, as a fraction of the same gap. With it
// the factor is continuous everywhere (also below the barrier, where a
// hard barrier would jump as the rate changes sign); the price is a creep
// of at most eta / T per second below the barrier. The e law runs at most
// dtau^t + dt past a check of (12) that fails, so the creep stays within
// 2 eta, a fifth of the margin b keeps above the hard bound.
inline constexpr double kGuardSoftening = 0.01;

// The factor for one guarded quantity with margin h - b above its barrier
// and rate dh/dt under the unscaled command: min(1, (max(0, margin) + eta)
// / (horizon max(0, -rate) + eta)). Above the barrier it keeps
// d(h - b)/dt >= -(h - b + eta) / horizon; below it, |dh/dt| <= eta / T.
double barrier_factor(double margin, double rate, double horizon, double eta);

// sigma_min^2 barrier [m^2] and d(q, F^c) barrier [rad or m].
double guard_sigma_sq_bound(const ControllerParams& p);
double guard_distance_bound(const ControllerParams& p);

// The guard's constants for one parameter set: the two barriers and the
// two softenings. They depend on the parameters only, so the controller
// computes them once (set_params) instead of in every evaluation.
struct GuardBounds {
  double distance = 0.0;  // guard_distance_bound [rad or m]
  double eta_d = 0.0;     // softening of the distance barriers [rad or m]
  double sigma_sq = 0.0;  // guard_sigma_sq_bound [m^2]
  double eta_s = 0.0;     // softening of the sigma_min^2 barrier [m^2]
};
GuardBounds guard_bounds(const ControllerParams& p);

// An upper bound [m^2] on how far sigma_min^2 can fall from q to q_to,
// sigma_min_sq at q minus sigma_min^2 at q_to, for a serial chain
// (robot.tree.active false) with the platform fixed, from the joint steps
// |q_to - q| and sigma_min_sq alone. The guard skips its point ahead when
// this bound already leaves the factor at 1.
double sigma_sq_drop_bound(const Robot& robot, const VecQ& q, const VecQ& q_to, double sigma_min_sq);

// The factor in [0, 1] for joint rates u_q at configuration q (kinematics
// k at q; k.JJt must be set). horizon: T [s], > 0. The second form takes
// guard_bounds(p) precomputed; both give the same factor.
double e_guard_scale(const Robot& robot, const ControllerParams& p, const State& s, const Kinematics& k,
                     const VecQ& u_q, double horizon);
double e_guard_scale(const Robot& robot, const GuardBounds& g, const State& s, const Kinematics& k, const VecQ& u_q,
                     double horizon);

}  // namespace mm

// The switching conditions of section IV, one small function each.
#pragma once

#include <cstdint>

#include "core/control/params.hpp"
#include "core/model/kinematics.hpp"

namespace mm {

// How fast the e law moves the switching quantities.
struct SwitchRates {
  bool valid = false;
  double sigma_min_sq = 0.0;  // d(sigma_min^2)/dt over the last step [m^2/s]
  VecQ qdot;                  // joint rates of the last step
};

// (12): leave e when ||J^+|| >= rho' or d(q, F^c) <= eps^e'. With
// predictive_switch, also when sigma_min^2, extrapolated at its measured
// rate, or the distance to a constraint plane, at the joint rates, would
// reach the hard bounds of (10)/(11) within horizon [s] (docs/controller.md, "Where mmsim departs": predictive
// switching): the transition's first half still runs the e law.
// The rule that fires, in this order; None: e goes on.
enum class EExit : std::uint8_t {
  None,
  Sigma,          // ||J^+|| >= rho'
  Distance,       // d(q, F^c) <= eps^e'
  SigmaAhead,     // predicted: ||J^+|| would reach rho within horizon
  DistanceAhead,  // predicted: d(q, F^c) would fall to eps^e within horizon
};
inline constexpr int kEExitCount = 5;
// A rule's name for people, "||J^+|| >= rho'", and for files (JSON, CSV:
// no commas or quotes), "sigma"; "" for None.
const char* e_exit_name(EExit e);
const char* e_exit_key(EExit e);
EExit e_exit_rule(const Robot& robot, const State& s, const Kinematics& k, const ControllerParams& p,
                  const SwitchRates& rates, double horizon);
inline bool should_leave_e(const Robot& robot, const State& s, const Kinematics& k, const ControllerParams& p,
                           const SwitchRates& rates, double horizon) {
  return e_exit_rule(robot, s, k, p, rates, horizon) != EExit::None;
}

// (16): q within delta^m' of q* (q1 wrapped).
bool reached_q_star(const VecQ& q, const ControllerParams& p);

// eps^m' as the m and p laws use it: the configured value, or 0.4 ||f|| for
// an arm folded so far that |align| <= ||f|| could not otherwise get past it
// (in p, |align| = ||f|| |cos|). Then p still ends, at a reachable
// threshold, and m still makes progress between two p intervals. Continuous
// in ||f||, and equal to eps^m' whenever ||f|| >= 2.5 eps^m'.
double effective_eps_m_switch(const Kinematics& k, const ControllerParams& p);

// How much of the m law holds the EE still, in [0, 1]: min(1, (||f|| /
// eps^m)^2). Near f = 0 (the EE on the first joint's axis) align is small
// at every heading and the platform cannot hold the EE (docs/controller.md,
// "f = 0"): there m moves the arm toward q* with the platform held, and
// the weight blends the two laws so that the controls stay continuous.
double ee_hold_weight(const Kinematics& k, const ControllerParams& p);

// (17): |align| <= eps^m' (effective); never while ||f|| < eps^m, where p
// could not raise |align| and m moves the arm off f = 0 instead. With predictive_switch, also when |align|,
// extrapolated at its measured rate abs_align_rate [m/s] over horizon [s],
// would fall below eps^m: section IV-C needs |align| >= eps^m through the
// first half of m -> t -> p, where the m law still divides by align.
bool platform_blocks_m(const Kinematics& k, const ControllerParams& p, double abs_align_rate, double horizon);

// The |align| that ends p (21). delta^p when ||f|| allows it, else a value
// between eps^m' and ||f|| that rotation can reach (docs/controller.md, "Folded arms and p").
double p_exit_threshold(const Kinematics& k, const ControllerParams& p);

// Sign of u_w in p (docs/controller.md, "Where mmsim departs": p's turning direction): turn so that q1 (q1' = -u_w)
// keeps moving toward q1*, the way m moves it, so p and m cannot undo each other. When q1 is already at q1*, turn so
// that align heads for its sign at q*.
double p_direction(const Kinematics& k, const VecQ& q, const ControllerParams& p, double align_at_star);

}  // namespace mm

// Keeping q* feasible when the joint limits change under it (live edits):
// a q* too close to a new limit is moved inside, far enough that the
// conditions on q* (d(q*, F^c) > eps^e' with the dwell margin delta^m') can
// hold again.
#pragma once

#include <string>

#include "core/control/params.hpp"
#include "core/model/robot.hpp"

namespace mm {

// Moves each limited q*_i at least eps^e' + delta^m' (or to the middle of a
// range too narrow for that) inside its limits. Returns a message naming
// the joints it moved, or an empty string when q* was already clear.
std::string fit_q_star_to_limits(const Robot& robot, ControllerParams& params);

}  // namespace mm

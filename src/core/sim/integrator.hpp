// Exact integration of System 1 over one step with the controls held
// constant (zero-order hold): the platform follows a circular arc (7), the
// joints move linearly (6).
#pragma once

#include "core/model/state.hpp"

namespace mm {

// heading: (cos, sin) of s.theta, which the kinematics already hold.
void integrate_zoh(State& s, const Controls& u, double dt, const Vec2& heading);
// The same from `from` into `to` (the same arithmetic; to may be from):
// the step writes the new state beside the old one instead of copying it.
void integrate_zoh(const State& from, State& to, const Controls& u, double dt, const Vec2& heading);

}  // namespace mm

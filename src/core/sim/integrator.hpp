// Exact integration of System 1 over one step with the controls held
// constant (zero-order hold): the platform follows a circular arc (7), the
// joints move linearly (6).
#pragma once

#include "core/model/state.hpp"

namespace mm {

// heading: (cos, sin) of s.theta, which the kinematics already hold.
void integrate_zoh(State& s, const Controls& u, double dt, const Vec2& heading);

}  // namespace mm

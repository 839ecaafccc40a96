// Exact integration of System 1 over one step with the controls held
// constant (zero-order hold): the platform follows a circular arc (7), the
// joints move linearly (6).
#pragma once

#include "core/model/state.hpp"

namespace mm {

void integrate_zoh(State& s, const Controls& u, double dt);

}  // namespace mm

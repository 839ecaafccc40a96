// The transition mode t (section IV-E, eq. 23): the previous mode's law is
// ramped down to zero over dtau^t, then the next mode's law is ramped up.
#pragma once

#include <algorithm>
#include <cmath>

namespace mm {

// Steps in one half of t: dtau^t rounded to whole steps of dt, at least one.
inline int transition_half_steps(double dtau_t, double dt) {
  return std::max(1, static_cast<int>(std::lround(dtau_t / dt)));
}

// g(tau) = |1 - tau / dtau|: Lipschitz (constant 1/dtau), g(0) = 1,
// g(dtau) = 0, g(2 dtau) = 1, and g in [0, 1] on [0, 2 dtau].
inline double transition_gain(double tau, double dtau) { return std::min(1.0, std::abs(1.0 - tau / dtau)); }

}  // namespace mm

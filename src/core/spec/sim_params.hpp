// The clock of a run ([sim]), shared by all its robots.
#pragma once

namespace mm {

// The longest run, in steps of dt: a run is counted in steps (a long), so it
// stays countable and finishable.
inline constexpr double kMaxSteps = 1e10;

struct SimParams {
  double dt = 0.001;         // fixed step [s]
  double duration = 20.0;    // simulated time [s]
  double tolerance = 0.001;  // converged: ||p_e - p_ref|| <= tolerance in e [m]

  bool operator==(const SimParams&) const = default;
};

}  // namespace mm

// The clock of a run ([sim]), shared by all its robots.
#pragma once

namespace mm {

struct SimParams {
  double dt = 0.001;         // fixed step [s]
  double duration = 20.0;    // simulated time [s]
  double tolerance = 0.001;  // converged: ||p_e - p_ref|| <= tolerance in e [m]
};

}  // namespace mm

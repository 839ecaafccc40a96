// Watches a run step by step and sums it up: convergence, the number of
// intervals per mode, and the guarantees' worst values.
#pragma once

#include <array>
#include <limits>

#include "core/sim/simulation.hpp"

namespace mm {

struct RunSummary {
  bool converged = false;  // ends in e with ||p_e - p_ref|| <= tolerance
  double t_converged = std::numeric_limits<double>::quiet_NaN();  // start of the final converged stretch [s]
  double final_error = 0.0;      // ||p_e - p_ref|| at the end [m]
  std::array<int, 4> intervals{};  // maximal intervals per mode, indexed by Mode (e, m, p, t)
  double max_jpinv_e = 0.0;      // max ||J^+|| over e and first halves of t that left e
  double min_d_feas = std::numeric_limits<double>::infinity();  // min d(q, F^c) over the run
  double max_ee_drift_mp = 0.0;  // largest EE displacement within one m/p stretch [m]
  long steps = 0;
  long wall_overlap_steps = 0;   // steps with a robot body inside a wall (Box2D world; caller fills)
  double wall_s = 0.0;           // filled by the caller
};

class RunMonitor {
 public:
  // Call once on the initial state and after every step.
  void observe(const Simulation& sim);
  const RunSummary& summary() const { return sum_; }

 private:
  RunSummary sum_;
  bool started_ = false;
  Mode last_mode_ = Mode::E;
  bool in_still_ = false;      // inside a stretch of m, p and t between them
  Vec2 still_start_ = Vec2::Zero();
  bool converged_now_ = false;
};

}  // namespace mm

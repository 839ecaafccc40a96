// Watches a cooperative run: each robot's RunSummary (the single-robot
// monitor), plus whether the object got to the end of its path, how far the
// grasp stretched and how far the object strayed from its reference.
#pragma once

#include <limits>
#include <vector>

#include "core/coop/coop_simulation.hpp"
#include "core/sim/run_monitor.hpp"

namespace mm {

struct CoopSummary {
  // Every robot converged (ends in e within sim.tolerance of its grasp
  // point) and the path parameter is at the end of the object path.
  bool converged = false;
  double t_converged = std::numeric_limits<double>::quiet_NaN();  // start of the final stretch [s]
  double final_error = 0.0;                                       // largest robot final error [m]
  bool path_finished = false;
  double path_s = 0.0;       // shared path parameter at the end, at most path_length [m]
  double path_length = 0.0;  // [m]
  // Largest change over the run of the distance between any two EEs from
  // its value at t = 0 [m]: the grasp stretch.
  double max_grasp_stretch = 0.0;
  // Largest distance between the EE-fitted object position and the
  // reference [m], and heading difference [rad].
  double max_object_error = 0.0;
  double max_object_heading_error = 0.0;
  long steps = 0;
  double wall_s = 0.0;  // filled by the caller
  std::vector<RunSummary> robots;
};

class CoopMonitor {
 public:
  explicit CoopMonitor(const CoopSimulation& sim);
  // Call once on the initial state and after every step.
  void observe(const CoopSimulation& sim);
  CoopSummary summary() const;

 private:
  std::vector<RunMonitor> robots_;
  std::vector<double> distance0_;  // pairwise EE distances at t = 0, row-major i < j [m]
  double max_stretch_ = 0.0;
  double max_object_error_ = 0.0;
  double max_heading_error_ = 0.0;
  bool converged_now_ = false;
  double t_converged_ = std::numeric_limits<double>::quiet_NaN();
  bool path_finished_ = false;
  double path_s_ = 0.0;
  double path_length_ = 0.0;
  long steps_ = 0;
};

}  // namespace mm

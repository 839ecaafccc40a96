// Watches a run of N robots step by step and sums it up: each robot's
// RobotSummary (robot_monitor.hpp), plus, in a transport, whether the object
// got to the end of its path, how far the grasp stretched and how far the
// object strayed from its reference.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "core/sim/robot_monitor.hpp"
#include "core/sim/run.hpp"

namespace mm {

struct TransportSummary {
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
};

struct RunSummary {
  std::vector<RobotSummary> robots;
  std::optional<TransportSummary> transport;
  // Every robot converged (ends in e within sim.tolerance of its
  // reference) and, in a transport, s is at the end of the object path.
  bool converged = false;
  double t_converged = std::numeric_limits<double>::quiet_NaN();  // start of the final stretch [s]
  double final_error = 0.0;                                       // largest robot final error [m]
  long steps = 0;
  double wall_s = 0.0;  // filled by the caller
  // Whether any robot broke g.
  bool broke(Guarantee g) const {
    for (const RobotSummary& r : robots) {
      if (r.broke(g)) return true;
    }
    return false;
  }
  bool guarantees_kept() const {
    for (const RobotSummary& r : robots) {
      if (!r.guarantees_kept()) return false;
    }
    return true;
  }
};

class RunMonitor {
 public:
  explicit RunMonitor(const Run& run);
  // Call once on the initial state and after every step.
  void observe(const Run& run);
  RunSummary summary() const;
  const RobotMonitor& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<RobotMonitor> robots_;
  std::vector<double> distance0_;  // pairwise EE distances at t = 0, row-major i < j [m]
  TransportSummary transport_;
  bool has_transport_ = false;
  bool converged_now_ = false;
  double t_converged_ = std::numeric_limits<double>::quiet_NaN();
  long steps_ = 0;
};

}  // namespace mm

// Several robots, each with its own hybrid controller (a Simulation), that
// carry one object along a pose path. They share one path parameter s: it
// advances at rate = min over robots of each controller's path rate, which
// is > 0 only while every robot is in e or in the first half of a
// transition out of e (the cooperative form of Remark 3). When any robot
// leaves e, every reference stops, so the others hold their grasp points
// still and the grasp never stretches.
#pragma once

#include <memory>
#include <vector>

#include "core/coop/coop_scenario.hpp"
#include "core/coop/grasp_reference.hpp"
#include "core/sim/simulation.hpp"

namespace mm {

class CoopSimulation {
 public:
  explicit CoopSimulation(const CoopScenario& scenario);
  CoopSimulation(const CoopSimulation&) = delete;  // robots point into scenario_
  CoopSimulation& operator=(const CoopSimulation&) = delete;

  // One step of sim.dt for every robot, in lockstep.
  void step();
  void reset();

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const Simulation& robot(int i) const { return *robots_[static_cast<std::size_t>(i)]; }
  const CoopScenario& scenario() const { return scenario_; }
  double time() const { return robots_.front()->time(); }
  long step_count() const { return robots_.front()->step_count(); }

  // The shared path parameter [m] and the rate of the coming step (ds/dt
  // divided by the path speed, in [0, 1]).
  double path_s() const { return robots_.front()->path_s(); }
  double path_rate() const { return rate_; }
  bool path_finished() const { return !(path_s() < scenario_.object_path.total_length()); }
  // The object's reference pose at path_s().
  Pose2 reference_pose() const { return sample_pose_path(scenario_.object_path, path_s()).pose; }
  // The object pose that best fits the EEs (least squares over the grasp
  // points: with the grasp never stretched, the pose the object has).
  Pose2 fitted_pose() const;
  bool finite() const;

 private:
  void share_path_rate();

  CoopScenario scenario_;
  std::vector<std::unique_ptr<GraspReference>> references_;
  std::vector<std::unique_ptr<Simulation>> robots_;
  double rate_ = 0.0;
  Vec2 grasp_centroid_ = Vec2::Zero();  // mean grasp point, object frame [m]
};

}  // namespace mm

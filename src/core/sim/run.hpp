// One run of N >= 1 robots on one clock: the thing every front end steps
// (mmsim-headless run, render and sweep, and the window). Each robot is a
// Simulation with its own hybrid controller. Robots that carry an object
// (a transport) share one path parameter s: it advances at rate = min over
// robots of each controller's path rate, which is > 0 only while every robot
// is in e or in the first half of a transition out of e (the cooperative
// form of Remark 3). When any robot leaves e, every reference stops, so the
// others hold their grasp points still and the grasp never stretches.
// A single-robot scenario is the N = 1 run without a transport; its step is
// exactly Simulation::step().
#pragma once

#include <memory>
#include <vector>

#include "core/sim/transport.hpp"
#include "core/spec/run_spec.hpp"
#include "core/sim/simulation.hpp"

namespace mm {

class Run {
 public:
  // Throws std::invalid_argument unless spec has N >= 1 robots and N references.
  explicit Run(const RunSpec& spec);
  explicit Run(const Scenario& scenario) : Run(single_robot_run(scenario)) {}
  Run(const Run&) = delete;  // the robots point into spec_ and transport_
  Run& operator=(const Run&) = delete;

  // One step of sim.dt for every robot, in lockstep.
  void step();
  // Back to t = 0.
  void reset();

  const RunSpec& spec() const { return spec_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const Simulation& robot(int i) const { return *robots_[static_cast<std::size_t>(i)]; }
  // For live edits (the window); a transport's shared rate is applied again
  // by share_path_rate() after them.
  Simulation& robot(int i) { return *robots_[static_cast<std::size_t>(i)]; }
  double time() const { return robots_.front()->time(); }
  long step_count() const { return robots_.front()->step_count(); }
  bool finite() const;
  // The mode one letter stands for (frames.json): e when every robot is in
  // e, else the mode of the first robot that is not.
  Mode headline_mode() const;

  // The transport, or null when the robots run apart.
  const Transport* transport() const { return transport_.get(); }
  // The shared path parameter [m] (robot 0's when the robots run apart) and,
  // in a transport, the rate of the coming step (ds/dt over the path speed,
  // in [0, 1]).
  double path_s() const { return robots_.front()->path_s(); }
  double path_rate() const { return rate_; }
  // Transport only: the object's reference pose at path_s(), the pose the
  // EEs imply, and whether s is at the end of the object path.
  Pose2 reference_pose() const { return transport_->reference_pose(path_s()); }
  Pose2 fitted_pose() const;
  bool path_finished() const { return transport_->path_finished(path_s()); }
  // Caps every controller's path rate to the smallest and computes the
  // coming step's controls (a transport; nothing otherwise).
  void share_path_rate();

 private:
  RunSpec spec_;
  std::unique_ptr<Transport> transport_;
  std::vector<std::unique_ptr<Simulation>> robots_;
  double rate_ = 0.0;
};

}  // namespace mm

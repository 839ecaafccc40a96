// A run stepped as `mmsim-headless run` steps it, for the front ends that
// sum a run up (run, the Python module): the stepper (core/sim/stepper.hpp)
// with the Box2D world plugged in where it changes the results (a single
// robot with props or walls: RunWorld::changes_results).
#pragma once

#include <optional>

#include "core/sim/stepper.hpp"
#include "world/run_world.hpp"

namespace mm {

class MonitoredRun {
 public:
  // The run keeps its own copy of spec; the monitor observes the initial state.
  explicit MonitoredRun(const RunSpec& spec);
  MonitoredRun(const MonitoredRun&) = delete;
  MonitoredRun& operator=(const MonitoredRun&) = delete;

  void step() { stepper_.step(); }
  // Back to t = 0, robot 0's set-point from the spec again (a [push] task or
  // set_target() moved it), the world and the monitor with it.
  void reset();

  Run& run() { return stepper_.run(); }
  const Run& run() const { return stepper_.run(); }
  // The single robot's world, or null (no props or walls, or a transport).
  const World* world() const { return world_ ? world_->single() : nullptr; }
  // The monitor's summary with the world's results (wall_s is the caller's).
  RunSummary summary() const { return stepper_.summary(); }

 private:
  std::optional<RunWorld> world_;  // before stepper_, which points to it
  Stepper stepper_;
};

}  // namespace mm

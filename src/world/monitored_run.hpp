// A run stepped as `mmsim-headless run` steps it, for every front end that
// sums a run up (run, the Python module): the Run, the Box2D world of a
// single robot that has props or walls (it changes the run only through a
// [push] task, and counts robot-wall overlaps for the summary), the [push]
// task, and the run monitor.
#pragma once

#include <optional>

#include "core/sim/run.hpp"
#include "core/sim/run_monitor.hpp"
#include "world/push_task.hpp"
#include "world/world.hpp"

namespace mm {

class MonitoredRun {
 public:
  // The run keeps its own copy of spec; the monitor observes the initial state.
  explicit MonitoredRun(const RunSpec& spec);
  MonitoredRun(const MonitoredRun&) = delete;
  MonitoredRun& operator=(const MonitoredRun&) = delete;

  // One step: the run, the world, the push task, then the monitor.
  void step();
  // Back to t = 0, the world and the monitor with it.
  void reset();

  Run& run() { return run_; }
  const Run& run() const { return run_; }
  // The single robot's world, or null (no props or walls, or a transport).
  const World* world() const { return world_ ? &*world_ : nullptr; }
  // The monitor's summary, with the world's overlap count and the push
  // task's result (wall_s is left for the caller).
  RunSummary summary() const;

 private:
  void start();  // the world, the push task and the monitor at the run's t = 0
  Run run_;
  std::optional<World> world_;
  std::optional<PushTask> push_;
  std::optional<RunMonitor> monitor_;
};

}  // namespace mm

// The one loop body of every front end (the window, render, run, sweep and
// Python): one step of the run, then what a front end plugs in from
// outside the core (a StepHook: the Box2D world and the [push] task,
// world/run_world.hpp), then the run monitor and, for a sweep, the
// early-stop detector. A front end adds only what is its own: frames, the
// trace, drawing. A new per-step effect is written here once.
#pragma once

#include <optional>

#include "core/sim/run.hpp"
#include "core/sim/run_monitor.hpp"
#include "core/sim/settle_detector.hpp"

namespace mm {

class StepHook {
 public:
  virtual ~StepHook() = default;
  // Right after each run.step(), before the monitor observes it.
  virtual void after_step(Run& run) = 0;
  // After run.reset(): back to the run's state at t = 0.
  virtual void after_reset(const Run& run) = 0;
  // What the hook adds to the monitor's summary (overlap counts, the push
  // task's result).
  virtual void add_results(RunSummary& summary) const = 0;
};

class Stepper {
 public:
  // The run keeps its own copy of spec; the monitor observes the initial
  // state. hook (may be null) must outlive the stepper. early_stop: watch
  // for the run having settled (settle_detector.hpp).
  explicit Stepper(const RunSpec& spec, StepHook* hook = nullptr, bool early_stop = false);
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  // One step of sim.dt for every robot, the hook, the monitor, the detector.
  void step();
  // Back to t = 0 (live edits stay in force), the hook and the monitor with it.
  void reset();

  Run& run() { return run_; }
  const Run& run() const { return run_; }
  const RunMonitor& monitor() const { return *monitor_; }
  // The monitor's summary with the hook's results (wall_s is the caller's).
  RunSummary summary() const;
  // With early_stop: the steps left would repeat the last exactly, so no
  // column of the summary but steps could change (docs/headless.md, "Early stop").
  bool settled() const { return settled_; }
  // Whether the state is finite, checked now: a caller checks it every few
  // hundred steps (NaN spreads, so a check per step is not needed).
  bool finite() const { return run_.finite(); }

 private:
  void start();
  Run run_;
  StepHook* hook_;
  bool early_stop_;
  std::optional<RunMonitor> monitor_;
  std::optional<SettleDetector> settle_;
  bool settled_ = false;
};

}  // namespace mm

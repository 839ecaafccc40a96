// Fixed-step simulation decoupled from the frame rate: every frame owes the
// sim wall_dt * speed seconds of simulated time, paid in whole steps of dt.
// A frame may spend at most a budget of wall time on steps; what it cannot
// pay is dropped (the sim falls behind the wall clock and says so) instead
// of piling up into ever longer frames.
#pragma once

#include <algorithm>
#include <chrono>

namespace mm::app {

class SimClock {
 public:
  // dt: the sim step [s].
  explicit SimClock(double dt) : dt_(dt) {}

  // A stalled frame (the window being dragged, a breakpoint) counts as at
  // most this much wall time [s], so the sim never jumps ahead by seconds.
  static constexpr double kMaxFrameWall = 0.1;
  // Wall time [s] a frame may spend stepping the sim.
  static constexpr double kStepBudget = 0.050;

  // Adds one frame of wall_dt [s] at speed [sim s per wall s]; returns the
  // number of steps now due.
  long advance(double wall_dt, double speed);
  // The frame took `taken` of the steps advance() returned: the rest are
  // forgotten. lagging() turns on when steps were dropped and off after one
  // second of wall time without a drop.
  void settle(long due, long taken, double wall_dt);
  bool lagging() const { return lagging_; }
  // Forget what is owed (pause, reset, single step).
  void clear() { owed_ = 0.0; }
  double dt() const { return dt_; }
  // Another run's step (Open, a [sim] edit): what was owed is forgotten.
  void set_dt(double dt) {
    dt_ = dt;
    owed_ = 0.0;
  }

  // One running frame: advance(), then steps until they are paid, the
  // budget is spent, or step() returns false (the sim halted or paused:
  // then what is owed is forgotten, and it is not a lag); settle().
  // limit >= 0 caps the steps (the rest of --exit-after); < 0: no cap.
  template <class Step>
  void pay(double wall_dt, double speed, long limit, Step step) {
    using Clock = std::chrono::steady_clock;
    long due = advance(wall_dt, speed);
    if (limit >= 0) due = std::min(due, limit);
    const Clock::time_point t0 = Clock::now();
    long taken = 0;
    while (taken < due) {
      const bool go_on = step();
      ++taken;
      if (!go_on) {
        // Stopped by the run (halted, or paused at T), not behind it.
        clear();
        return;
      }
      // The clock is read every 64 steps only: it costs more than a step.
      if ((taken & 63) == 0 && std::chrono::duration<double>(Clock::now() - t0).count() > kStepBudget) break;
    }
    settle(due, taken, wall_dt);
  }

 private:
  double dt_;
  double owed_ = 0.0;        // simulated time owed, not yet stepped [s]
  double since_drop_ = 0.0;  // wall time since steps were last dropped [s]
  bool lagging_ = false;
};

}  // namespace mm::app

// Fixed-step simulation decoupled from the frame rate: every frame owes the
// sim wall_dt * speed seconds of simulated time, paid in whole steps of dt.
// A frame may spend at most a budget of wall time on steps; what it cannot
// pay is dropped (the sim falls behind the wall clock and says so) instead
// of piling up into ever longer frames.
#pragma once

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

 private:
  double dt_;
  double owed_ = 0.0;       // simulated time owed, not yet stepped [s]
  double since_drop_ = 0.0; // wall time since steps were last dropped [s]
  bool lagging_ = false;
};

}  // namespace mm::app

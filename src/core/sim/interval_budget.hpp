// The chattering rule (docs/controller.md, "Chattering"): a run may make at
// most kMaxModeIntervals mode intervals in its first kIntervalWindow
// seconds. No closed-form bound on the e-law travel per e interval is tight
// enough to be useful (it depends on where the target lies), so the loader
// checks the rule by a dry run of the kinematic model, which is exactly the
// run the user asked for: the same code, parameters, q0 and reference.
#pragma once

#include <string>

#include "core/control/mode.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

// e, m and p intervals count. A t interval lies between every two of them,
// so it is not counted again: 30 intervals are 29 transitions.
inline constexpr int kMaxModeIntervals = 30;
inline constexpr double kIntervalWindow = 60;  // [s]

struct IntervalCount {
  int intervals = 0;    // maximal e, m and p intervals begun in [0, window]
  double window = 0.0;  // min(run length, kIntervalWindow) [s]
  bool finite = true;   // false: the state became non-finite on the way
  bool over() const { return intervals > kMaxModeIntervals; }
};

// Counts the intervals of a run as it goes, one observe() per step: the
// dry run below and a sweep's sample (which is its own dry run) share it.
class IntervalCounter {
 public:
  IntervalCounter(Mode first, double run_s, double dt);
  void observe(long step, Mode now) {
    if (step > window_steps_ || now == last_) return;
    last_ = now;
    if (now != Mode::T) ++count_.intervals;
  }
  const IntervalCount& count() const { return count_; }

 private:
  IntervalCount count_;
  long window_steps_;
  Mode last_;
};

// Runs the scenario's kinematic model over its first min(duration, 60 s)
// and counts mode intervals. A [push] task moves the target from the Box2D
// world's prop, which the core cannot see; the count then uses the fixed
// initial target, so the rule is skipped for push scenarios.
IntervalCount count_mode_intervals(const Scenario& scenario);

// "the run chatters: 73 mode intervals (e, m and p; t not counted) in its
// first 60 s, more than 30": the rule and the numbers, for every front end.
std::string chatter_message(const IntervalCount& count);

}  // namespace mm

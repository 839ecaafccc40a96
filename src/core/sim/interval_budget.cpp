#include "core/sim/interval_budget.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/number_text.hpp"
#include "core/sim/simulation.hpp"

namespace mm {

IntervalCounter::IntervalCounter(Mode first, double run_s, double dt)
    : window_steps_(std::lround(std::min(run_s, kIntervalWindow) / dt)), last_(first) {
  count_.intervals = 1;
  count_.window = std::min(run_s, kIntervalWindow);
}

IntervalCount count_mode_intervals(const Scenario& scenario) {
  Simulation sim(scenario);
  IntervalCounter counter(sim.mode().mode, scenario.sim.duration, scenario.sim.dt);
  const long steps = std::lround(counter.count().window / scenario.sim.dt);
  for (long k = 1; k <= steps; ++k) {
    sim.step();
    counter.observe(k, sim.mode().mode);
    // NaN spreads, so a check every 256 steps still catches it.
    if ((k & 255) == 0 && !sim.finite()) {
      IntervalCount c = counter.count();
      c.finite = false;
      return c;
    }
  }
  return counter.count();
}

std::string chatter_message(const IntervalCount& count) {
  return "the run chatters: " + std::to_string(count.intervals) +
         " mode intervals (e, m and p; the transitions between them not counted) in its first " +
         number_text(count.window) + " s, more than " + std::to_string(kMaxModeIntervals);
}

}  // namespace mm

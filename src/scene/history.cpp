#include "scene/history.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/simulation.hpp"

namespace mm::scene {

namespace {

long steps_of(double period, double dt) { return std::max(1L, std::lround(period / dt)); }

// The first multiple of every strictly after step.
long next_multiple(long step, long every) { return (step / every + 1) * every; }

}  // namespace

History::History(double dt, const HistoryOptions& opt)
    : opt_(opt),
      trail_every_(steps_of(opt.trail_period, dt)),
      ghost_every_(steps_of(opt.ghost_period, dt)),
      series_every_(steps_of(opt.series_period, dt)),
      trail_(static_cast<std::size_t>(std::lround(opt.trail_seconds / opt.trail_period)) + 1),
      ghosts_(static_cast<std::size_t>(std::max(0, opt.ghost_count))),
      series_(static_cast<std::size_t>(std::lround(opt.series_seconds / opt.series_period)) + 1) {
  clear();
}

void History::clear() {
  trail_.clear();
  ghosts_.clear();
  series_.clear();
  next_trail_ = next_series_ = 0;
  next_ghost_ = ghost_every_;  // the start pose is the current one, not a ghost
  last_step_ = -1;
}

void History::record(const Simulation& sim) {
  const long step = sim.step_count();
  if (step < last_step_) clear();
  if (step == last_step_) return;
  last_step_ = step;
  const Kinematics& k = sim.kinematics();

  if (step >= next_trail_) {
    trail_.push({sim.time(), k.p_e});
    next_trail_ = next_multiple(step, trail_every_);
  }
  if (step >= next_ghost_) {
    ghosts_.push({sim.time(), sim.state()});
    next_ghost_ = next_multiple(step, ghost_every_);
  }
  if (step >= next_series_) {
    series_.push({sim.time(), sim.mode().mode, k.jpinv(), k.d_feas, k.align, sim.tracking_error(), sim.controls().u_v,
                  sim.controls().u_w});
    next_series_ = next_multiple(step, series_every_);
  }
}

}  // namespace mm::scene

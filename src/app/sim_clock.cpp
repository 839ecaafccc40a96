#include "app/sim_clock.hpp"

#include <algorithm>
#include <cmath>

namespace mm::app {

long SimClock::advance(double wall_dt, double speed) {
  owed_ += std::clamp(wall_dt, 0.0, kMaxFrameWall) * std::max(speed, 0.0);
  // The small slack keeps 0.1 s / 1 ms from rounding to 99 steps.
  const long due = static_cast<long>(std::floor(owed_ / dt_ + 1e-9));
  owed_ -= static_cast<double>(due) * dt_;
  owed_ = std::max(owed_, 0.0);
  return due;
}

void SimClock::settle(long due, long taken, double wall_dt) {
  if (taken < due) {
    lagging_ = true;
    since_drop_ = 0.0;
    owed_ = 0.0;
    return;
  }
  since_drop_ += wall_dt;
  if (since_drop_ >= 1.0) lagging_ = false;
}

}  // namespace mm::app

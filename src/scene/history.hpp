// What the picture needs from the past of a run: the EE trail, ghost poses
// at whole seconds (the paper's Fig. 7: current pose plus three earlier
// ones), and per-step scalars for plots. Every buffer is a ring allocated in
// the constructor, so recording never touches the heap.
#pragma once

#include "core/control/mode.hpp"
#include "core/model/state.hpp"
#include "scene/ring.hpp"

namespace mm {
class Simulation;
}

namespace mm::scene {

struct HistoryOptions {
  double trail_seconds = 20.0;   // [s] how far back the EE trail reaches
  double trail_period = 0.01;    // [s] one trail point per period (2000 points at 20 s)
  double ghost_period = 1.0;     // [s] ghosts at whole multiples of this sim time
  int ghost_count = 3;           // ghosts kept (the newest ones)
  double series_seconds = 60.0;  // [s] how far back the plot series reach
  double series_period = 0.01;   // [s]
};

struct TrailPoint {
  double t = 0.0;         // sim time [s]
  Vec2 p = Vec2::Zero();  // EE, world frame [m]
};

struct Ghost {
  double t = 0.0;  // sim time of the snapshot [s]
  State state;     // FK is recomputed when drawn: a State is all it takes
};

// One row of the plot series, the trace's scalars at time t.
struct SeriesSample {
  double t = 0.0;  // [s]
  Mode mode = Mode::E;
  double jpinv = 0.0;   // ||J^+|| [1/m], +inf at a singularity
  double d_feas = 0.0;  // d(q, F^c), +inf without limits
  double align = 0.0;   // [m]
  double error = 0.0;   // ||p_ref - p_e|| [m]
  double u_v = 0.0;     // [m/s]
  double u_w = 0.0;     // [rad/s]
};

class History {
 public:
  // dt: the sim step [s], to turn the periods into step counts.
  explicit History(double dt, const HistoryOptions& opt = {});

  // Call after every step (and once before the first). Samples are taken at
  // the first recorded step at or after each period boundary, so calling
  // less often only thins them out. A sim that went back in time (reset)
  // clears the history first.
  void record(const Simulation& sim);
  void clear();

  const Ring<TrailPoint>& trail() const { return trail_; }  // oldest first
  const Ring<Ghost>& ghosts() const { return ghosts_; }     // oldest first
  const Ring<SeriesSample>& series() const { return series_; }
  const HistoryOptions& options() const { return opt_; }

 private:
  HistoryOptions opt_;
  long trail_every_, ghost_every_, series_every_;           // periods in steps
  long next_trail_ = 0, next_ghost_ = 0, next_series_ = 0;  // next step to sample
  long last_step_ = -1;
  Ring<TrailPoint> trail_;
  Ring<Ghost> ghosts_;
  Ring<SeriesSample> series_;
};

}  // namespace mm::scene

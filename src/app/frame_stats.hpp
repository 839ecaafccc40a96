// Frame rate bookkeeping for the panel and the exit line
// "mmsim: N frames, X ms/frame mean (Y frames/s)".
#pragma once

#include <cstdio>

namespace mm::app {

class FrameStats {
 public:
  // wall_dt: the whole last frame [s], swap included.
  void add(double wall_dt) {
    ++frames_;
    total_s_ += wall_dt;
  }
  long frames() const { return frames_; }
  double mean_ms() const { return frames_ > 0 ? 1e3 * total_s_ / frames_ : 0.0; }
  void print(std::FILE* out) const {
    if (frames_ == 0) return;
    std::fprintf(out, "mmsim: %ld frames, %.1f ms/frame mean (%.0f frames/s)\n", frames_, mean_ms(), 1e3 / mean_ms());
  }

 private:
  long frames_ = 0;
  double total_s_ = 0.0;
};

}  // namespace mm::app

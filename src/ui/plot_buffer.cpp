#include "ui/plot_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/control/mode.hpp"

namespace mm::ui {

PlotBuffer::PlotBuffer(int capacity) : capacity_(capacity), t_(capacity) {
  for (auto& v : v_) v.resize(capacity);
}

void PlotBuffer::push(double t, const std::array<float, kSeriesCount>& values) {
  const int slot = size_ < capacity_ ? (head_ + size_) % capacity_ : head_;
  t_[slot] = t;
  for (int s = 0; s < kSeriesCount; ++s) v_[s][slot] = values[s];
  if (size_ < capacity_) {
    ++size_;
  } else {
    head_ = (head_ + 1) % capacity_;
  }
}

void PlotBuffer::clear() { head_ = size_ = 0; }

int PlotBuffer::nearest(double t) const {
  if (size_ == 0) return -1;
  // The first sample at or after t, by bisection, then the nearer of it
  // and the one before.
  int lo = 0, hi = size_ - 1;
  if (t >= time(hi)) return hi;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (time(mid) < t) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  if (lo > 0 && t - time(lo - 1) <= time(lo) - t) return lo - 1;
  return lo;
}

float PlotBuffer::max_abs(int series, double since) const {
  float m = 0.0f;
  for (int i = 0; i < size_; ++i) {
    const float v = value(series, i);
    if (time(i) >= since && std::isfinite(v)) m = std::max(m, std::abs(v));
  }
  return m;
}

std::string readout_text(const PlotBuffer& b, int i, int series, const std::string& name) {
  char text[96];
  const float v = b.value(series, i);
  if (series == kMode) {
    const int mode = static_cast<int>(v);
    const char letter = mode >= 0 && mode < kModeCount ? mode_char(static_cast<Mode>(mode)) : '?';
    std::snprintf(text, sizeof text, "t = %.3f s\nmode %c", b.time(i), letter);
  } else if (std::isfinite(v)) {
    std::snprintf(text, sizeof text, "t = %.3f s\n%s = %.4g", b.time(i), name.c_str(), v);
  } else {
    std::snprintf(text, sizeof text, "t = %.3f s\n%s = inf", b.time(i), name.c_str());
  }
  return text;
}

}  // namespace mm::ui

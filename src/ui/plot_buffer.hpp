// Scrolling time series for the panel's plots: a fixed-capacity ring of
// samples, so recording never allocates after construction.
#pragma once

#include <array>
#include <vector>

namespace mm::ui {

enum Series { kMode, kJpinv, kDFeas, kAlign, kUv, kUw, kUq1, kSeriesCount };

class PlotBuffer {
 public:
  explicit PlotBuffer(int capacity = 4096);
  // One sample per call; values[s] for every series.
  void push(double t, const std::array<float, kSeriesCount>& values);
  void clear();
  int size() const { return size_; }
  // i = 0 is the oldest sample kept.
  double time(int i) const { return t_[index(i)]; }
  float value(int series, int i) const { return v_[series][index(i)]; }

 private:
  int index(int i) const { return (head_ + i) % capacity_; }
  int capacity_;
  int head_ = 0, size_ = 0;
  std::vector<double> t_;
  std::array<std::vector<float>, kSeriesCount> v_;
};

}  // namespace mm::ui

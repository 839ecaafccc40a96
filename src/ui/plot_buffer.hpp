// Scrolling time series for the panel's plots: a fixed-capacity ring of
// samples, so recording never allocates after construction; and the
// read-out of one sample, shown where the pointer hovers a plot.
#pragma once

#include <array>
#include <string>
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
  // The sample nearest in time to t [s] (the earlier of two as near); -1
  // when empty. Times increase with i (cleared on a reset).
  int nearest(double t) const;
  // The largest finite |value| of a series over the samples at or after
  // `since` [s]; 0 when there are none.
  float max_abs(int series, double since) const;

 private:
  int index(int i) const { return (head_ + i) % capacity_; }
  int capacity_;
  int head_ = 0, size_ = 0;
  std::vector<double> t_;
  std::array<std::vector<float>, kSeriesCount> v_;
};

// "t = 1.234 s\nNAME = 3.21" for sample i of a value series, "t = 1.234 s\n
// mode m" for kMode.
std::string readout_text(const PlotBuffer& b, int i, int series, const std::string& name);

}  // namespace mm::ui

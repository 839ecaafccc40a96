#include "ui/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mm::ui {

double time_tick_step(double span_s, float width_px, float min_px) {
  if (!(span_s > 0.0) || !(width_px > 0.0f)) return 1.0;
  const double at_least = span_s * min_px / width_px;  // [s] between ticks
  const double decade = std::pow(10.0, std::floor(std::log10(at_least)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= at_least) return m * decade;
  }
  return 10.0 * decade;
}

std::vector<float> spread_lines(const std::vector<float>& ys, float min_gap) {
  std::vector<float> out = ys;
  if (ys.size() < 2) return out;
  // By height, bottom (largest y) first; equal heights share one slot.
  std::vector<std::size_t> order(ys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ys[a] > ys[b]; });
  // Upward from the lowest line: each distinct height at least min_gap above
  // the one below it.
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::size_t i = order[k], below = order[k - 1];
    if (ys[i] == ys[below]) {
      out[i] = out[below];
      continue;
    }
    out[i] = std::min(ys[i], out[below] - min_gap);
  }
  return out;
}

}  // namespace mm::ui

#include "offscreen/compare_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "offscreen/plot_canvas.hpp"
#include "scene/palette.hpp"

namespace mm::offscreen {

namespace {

using scene::Layer;
namespace palette = scene::palette;

// The two sides in the colours of the e and m modes: distinct for colour-
// blind readers (the Okabe-Ito pair the mode table uses).
scene::Color side_colour(bool b) { return scene::srgb(b ? 0xE69F00 : 0x0072B2); }

struct Area {
  float x0, y0, x1, y1;  // [px], y down
  float x(double v, double lo, double hi) const { return x0 + static_cast<float>((v - lo) / (hi - lo)) * (x1 - x0); }
  float y(double v, double lo, double hi) const { return y1 - static_cast<float>((v - lo) / (hi - lo)) * (y1 - y0); }
};

// Ticks along x from lo to hi at step, with their numbers under the area.
void x_ticks(Canvas& cv, const Area& a, double lo, double hi, double step) {
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
    const float x = a.x(v, lo, hi);
    cv.line(x, a.y0, x, a.y1, 1.0f, palette::grid_minor, Layer::Grid);
    cv.text(tick_text(v, step), x, a.y1 + 8.0f, 0.5f, 0.0f, palette::ink);
  }
}

void y_ticks(Canvas& cv, const Area& a, double hi, double step) {
  for (double v = 0.0; v <= hi + 1e-9 * step; v += step) {
    const float y = a.y(v, 0.0, hi);
    cv.line(a.x0, y, a.x1, y, 1.0f, palette::grid_minor, Layer::Grid);
    cv.text(tick_text(v, step), a.x0 - 8.0f, y, 1.0f, 0.5f, palette::ink);
  }
}

std::string seconds(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", v);
  return text;
}

// The fraction of the pairs converged by t: a step up of 1/pairs at each time.
void ecdf(Canvas& cv, const Area& a, std::vector<double> times, long pairs, double t_max, bool b) {
  std::sort(times.begin(), times.end());
  const scene::Color c = side_colour(b);
  double x = 0.0, f = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double next = static_cast<double>(i + 1) / static_cast<double>(pairs);
    cv.line(a.x(x, 0, t_max), a.y(f, 0, 1), a.x(times[i], 0, t_max), a.y(f, 0, 1), 2.0f, c, Layer::Robot);
    cv.line(a.x(times[i], 0, t_max), a.y(f, 0, 1), a.x(times[i], 0, t_max), a.y(next, 0, 1), 2.0f, c, Layer::Robot);
    x = times[i];
    f = next;
  }
  cv.line(a.x(x, 0, t_max), a.y(f, 0, 1), a.x1, a.y(f, 0, 1), 2.0f, c, Layer::Robot);
}

}  // namespace

void build_compare_plot_scene(const study::PairedComparison& c, const render::Font& font, scene::Scene& out) {
  out.clear_all();
  out.clear = scene::srgb(0xFFFFFF);
  Canvas cv{kComparePlotHeight, font, out};
  cv.text("A: " + c.a.label, 70.0f, 10.0f, 0.0f, 0.0f, side_colour(false));
  cv.text("B: " + c.b.label, 70.0f, 28.0f, 0.0f, 0.0f, side_colour(true));

  // Left: the ECDFs over the paired samples.
  const Area left{70.0f, 70.0f, 500.0f, 380.0f};
  double t_max = 0.0;
  for (double t : c.times_a) t_max = std::max(t_max, t);
  for (double t : c.times_b) t_max = std::max(t_max, t);
  t_max = t_max > 0.0 ? 1.05 * t_max : 1.0;
  x_ticks(cv, left, 0.0, t_max, nice_step(t_max, 8));
  y_ticks(cv, left, 1.0, 0.2);
  if (c.pairs > 0) {
    ecdf(cv, left, c.times_a, c.pairs, t_max, false);
    ecdf(cv, left, c.times_b, c.pairs, t_max, true);
  }
  cv.frame(left.x0, left.y0, left.x1, left.y1, palette::ink_muted);
  cv.text("converged by t, of " + std::to_string(c.pairs) + " paired samples", left.x0, left.y0 - 8.0f, 0.0f, 1.0f,
          palette::ink);
  cv.text("t_converged [s]", 0.5f * (left.x0 + left.x1), left.y1 + 28.0f, 0.5f, 0.0f, palette::ink);

  // Right: the paired differences B - A.
  const Area right{600.0f, 70.0f, 1060.0f, 380.0f};
  cv.text("t_converged B - A [s], " + std::to_string(c.both_converged) + " samples both converged", right.x0,
          right.y0 - 8.0f, 0.0f, 1.0f, palette::ink);
  if (!c.differences.empty()) {
    double lo = *std::min_element(c.differences.begin(), c.differences.end());
    double hi = *std::max_element(c.differences.begin(), c.differences.end());
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
    if (hi - lo < 1e-9) {
      lo -= 0.5;
      hi += 0.5;
    }
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    constexpr int kBins = 24;
    std::vector<int> count(kBins, 0);
    for (double d : c.differences) {
      ++count[static_cast<std::size_t>(std::clamp(static_cast<int>((d - lo) / (hi - lo) * kBins), 0, kBins - 1))];
    }
    const int top = std::max(1, *std::max_element(count.begin(), count.end()));
    const double y_top = std::ceil(1.1 * top);
    x_ticks(cv, right, lo, hi, nice_step(hi - lo, 8));
    y_ticks(cv, right, y_top, nice_step(y_top, 5));
    for (int k = 0; k < kBins; ++k) {
      if (count[static_cast<std::size_t>(k)] == 0) continue;
      const float x0 = right.x(lo + (hi - lo) * k / kBins, lo, hi) + 1.0f;
      const float x1 = right.x(lo + (hi - lo) * (k + 1) / kBins, lo, hi) - 1.0f;
      const float y0 = right.y(count[static_cast<std::size_t>(k)], 0.0, y_top);
      scene::Box bar;
      bar.c = cv.at(0.5f * (x0 + x1), 0.5f * (y0 + right.y1));
      bar.half = {0.5f * (x1 - x0), 0.5f * (right.y1 - y0)};
      bar.color = scene::srgb(0x56B4E9);
      bar.layer = Layer::Robot;
      out.boxes.push_back(bar);
    }
    const float zero = right.x(0.0, lo, hi), median = right.x(c.median, lo, hi);
    cv.line(zero, right.y0, zero, right.y1, 1.5f, palette::ink, Layer::Markers);
    cv.line(median, right.y0, median, right.y1, 2.0f, palette::alarm, Layer::Markers);
    cv.text("median " + seconds(c.median) + ", 95% [" + seconds(c.low) + ", " + seconds(c.high) + "]", right.x1,
            right.y0 + 6.0f, 1.0f, 0.0f, palette::alarm);
  } else {
    cv.text("no sample converged on both sides", 0.5f * (right.x0 + right.x1), 0.5f * (right.y0 + right.y1), 0.5f, 0.5f,
            palette::ink_muted);
  }
  cv.frame(right.x0, right.y0, right.x1, right.y1, palette::ink_muted);
  cv.text("B faster < 0 < A faster", 0.5f * (right.x0 + right.x1), right.y1 + 28.0f, 0.5f, 0.0f, palette::ink);
}

}  // namespace mm::offscreen

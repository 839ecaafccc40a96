#include "headless/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/sim/simulation.hpp"
#include "headless/render/plot_canvas.hpp"
#include "scene/palette.hpp"
#include "core/util/number_text.hpp"

namespace mm::headless {

namespace {

using scene::Layer;
namespace palette = scene::palette;

constexpr float kLine = 1.5f;  // data line width [px]

// 1, 2 or 5 times a power of ten, giving about `target` intervals.
double nice_step(double range, int target) {
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

std::string tick_text(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(v) < 0.5 * step ? 0.0 : v);
  return text;
}

std::string number_text(double v) { return mm::number_text(v, NumberStyle::Digits6); }

int level(Mode m) {  // bottom to top: e, m, p, t
  switch (m) {
    case Mode::E:
      return 0;
    case Mode::M:
      return 1;
    case Mode::P:
      return 2;
    case Mode::T:
      return 3;
  }
  return 0;
}

struct Panel {
  float x0, y0, x1, y1;  // [px], y down
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

void time_grid(Canvas& cv, const Panel& p, double t_end, double step, bool labels) {
  for (double t = 0.0; t <= t_end * (1.0 + 1e-9); t += step) {
    const float x = p.x0 + static_cast<float>(t / t_end) * p.width();
    cv.line(x, p.y0, x, p.y1, 1.0f, palette::grid_minor, Layer::Grid);
    if (labels) {
      cv.line(x, p.y1, x, p.y1 + 5.0f, 1.0f, palette::ink_muted, Layer::Markers);
      cv.text(tick_text(t, step), x, p.y1 + 8.0f, 0.5f, 0.0f, palette::ink);
    }
  }
}

void mode_panel(Canvas& cv, const Panel& p, const PlotSeries& series, double t_end) {
  const auto level_y = [&](int lv) {
    return p.y1 - (static_cast<float>(lv) + 0.5f) * p.height() / 4;
  };
  for (int lv = 0; lv < 4; ++lv) {
    cv.line(p.x0, level_y(lv), p.x1, level_y(lv), 1.0f, palette::grid_minor, Layer::Grid);
  }
  for (const ModeInfo& m : kModeTable) {
    cv.text(std::string(1, m.letter), p.x0 - 8.0f, level_y(level(m.mode)), 1.0f, 0.5f, palette::ink);
  }
  if (series.size() == 0) return;
  const auto x_of = [&](double t) { return p.x0 + static_cast<float>(t / t_end) * p.width(); };
  size_t start = 0;
  for (size_t i = 1; i <= series.size(); ++i) {
    if (i < series.size() && series.mode(i) == series.mode(start)) continue;
    const Mode m = series.mode(start);
    const float xa = x_of(series.t(start));
    const float xb = x_of(i < series.size() ? series.t(i) : series.t(i - 1));
    cv.line(xa, level_y(level(m)), xb, level_y(level(m)), 2.5f, scene::mode_color(m), Layer::Robot);
    if (i < series.size()) {
      cv.line(xb, level_y(level(m)), xb, level_y(level(series.mode(i))), 1.0f, palette::ink_muted,
              Layer::Path);
    }
    start = i;
  }
}

// ||J+|| as one polyline, thinned to at most four samples per pixel
// column (its first, lowest, highest and last, in time order), each at its
// own time: spikes keep their height and steep stretches stay smooth.
void jpinv_line(Canvas& cv, const Panel& p, const PlotSeries& series, double t_end, double y_max) {
  const auto x_of = [&](size_t i) {
    return p.x0 + static_cast<float>(series.t(i) / t_end) * p.width();
  };
  const auto y_of = [&](size_t i) {
    const double j = series.jpinv(i);
    const double clipped = std::isfinite(j) ? std::min(j, y_max) : y_max;
    return p.y1 - static_cast<float>(clipped / y_max) * p.height();
  };
  bool have_prev = false;
  float prev_x = 0, prev_y = 0;
  const auto to = [&](size_t i) {
    const float x = x_of(i), y = y_of(i);
    if (have_prev) cv.line(prev_x, prev_y, x, y, kLine, palette::ink, Layer::Robot);
    have_prev = true;
    prev_x = x;
    prev_y = y;
  };
  size_t i = 0;
  while (i < series.size()) {
    const int column = static_cast<int>(x_of(i));
    size_t end = i, lo = i, hi = i;
    while (end < series.size() && static_cast<int>(x_of(end)) == column) {
      if (y_of(end) > y_of(lo)) lo = end;  // pixel y grows downwards
      if (y_of(end) < y_of(hi)) hi = end;
      ++end;
    }
    size_t picks[4] = {i, std::min(lo, hi), std::max(lo, hi), end - 1};
    size_t last = series.size();
    for (const size_t k : picks) {
      if (k != last) to(k);
      last = k;
    }
    i = end;
  }
}

void jpinv_panel(Canvas& cv, const Panel& p, const PlotSeries& series, const PlotInfo& info,
                 double t_end) {
  double peak = 0.0;
  for (size_t i = 0; i < series.size(); ++i) {
    if (std::isfinite(series.jpinv(i))) peak = std::max(peak, series.jpinv(i));
  }
  // rho always in view with some room above; spikes past 2 rho are clipped.
  const double y_max = std::max(1.2 * info.rho, std::min(1.05 * peak, 2.0 * info.rho));
  const double step = nice_step(y_max, 6);
  for (double v = 0.0; v <= y_max * (1.0 + 1e-9); v += step) {
    const float y = p.y1 - static_cast<float>(v / y_max) * p.height();
    cv.line(p.x0, y, p.x1, y, 1.0f, palette::grid_minor, Layer::Grid);
    cv.text(tick_text(v, step), p.x0 - 8.0f, y, 1.0f, 0.5f, palette::ink);
  }
  const auto y_of = [&](double v) { return p.y1 - static_cast<float>(v / y_max) * p.height(); };
  cv.line(p.x0, y_of(info.rho), p.x1, y_of(info.rho), kLine, palette::alarm, Layer::Path);
  cv.dashed(p.x0, p.x1, y_of(info.rho_switch), kLine, palette::alarm, Layer::Path);
  jpinv_line(cv, p, series, t_end, y_max);
}

void legend(Canvas& cv, float x, float y, const PlotInfo& info) {
  constexpr float kRow = 20.0f, kSwatch = 26.0f;
  const auto entry = [&](int row, const std::string& name) {
    cv.text(name, x + kSwatch + 8.0f, y + kRow * static_cast<float>(row), 0.0f, 0.5f, palette::ink);
    return y + kRow * static_cast<float>(row);
  };
  for (int i = 0; i < 4; ++i) {
    const ModeInfo& m = kModeTable[i];
    const float ry = entry(i, std::string("mode ") + m.letter);  // the full legend does not fit
    cv.line(x, ry, x + kSwatch, ry, 2.5f, scene::mode_color(m.mode), Layer::Markers);
  }
  float ry = entry(5, "||J+|| [1/m]");
  cv.line(x, ry, x + kSwatch, ry, kLine, palette::ink, Layer::Markers);
  ry = entry(6, "rho  = " + number_text(info.rho));
  cv.line(x, ry, x + kSwatch, ry, kLine, palette::alarm, Layer::Markers);
  ry = entry(7, "rho' = " + number_text(info.rho_switch));
  cv.dashed(x, x + kSwatch, ry, kLine, palette::alarm, Layer::Markers);
}

}  // namespace

void PlotSeries::reserve(std::size_t samples) {
  t_.reserve(samples);
  mode_.reserve(samples);
  jpinv_.reserve(samples);
}

void PlotSeries::record(const Simulation& sim) {
  t_.push_back(sim.time());
  mode_.push_back(sim.mode().mode);
  jpinv_.push_back(static_cast<float>(sim.kinematics().jpinv()));
}

scene::Camera plot_camera(int width, int height) {
  scene::Camera cam;
  cam.width = width;
  cam.height = height;
  cam.pixels_per_meter = 1.0;
  cam.center = Vec2(0.5 * width, 0.5 * height);
  return cam;
}

void build_plot_scene(const PlotSeries& series, const PlotInfo& info, const render::Font& font,
                      int width, int height, scene::Scene& out) {
  out.clear_all();
  out.clear = scene::srgb(0xFFFFFF);
  Canvas cv{height, font, out};
  const double t_end = info.t_end > 0 ? info.t_end : 1.0;

  constexpr float kLeft = 80, kRight = 200, kTop = 52, kBottom = 56, kGap = 44;
  const float x1 = static_cast<float>(width) - kRight;
  const float y_end = static_cast<float>(height) - kBottom;
  const float mode_h = std::max(60.0f, 0.22f * (y_end - kTop));
  const Panel modes{kLeft, kTop, x1, kTop + mode_h};
  const Panel jpinv{kLeft, modes.y1 + kGap, x1, y_end};

  cv.text(info.title, kLeft, 10.0f, 0.0f, 0.0f, palette::ink);
  cv.text("mode", kLeft, modes.y0 - 8.0f, 0.0f, 1.0f, palette::ink);
  cv.text("||J+|| [1/m]", kLeft, jpinv.y0 - 8.0f, 0.0f, 1.0f, palette::ink);
  cv.text("t [s]", 0.5f * (jpinv.x0 + jpinv.x1), jpinv.y1 + 28.0f, 0.5f, 0.0f, palette::ink);

  const double t_step = nice_step(t_end, 10);
  time_grid(cv, modes, t_end, t_step, false);
  time_grid(cv, jpinv, t_end, t_step, true);
  mode_panel(cv, modes, series, t_end);
  jpinv_panel(cv, jpinv, series, info, t_end);
  cv.frame(modes.x0, modes.y0, modes.x1, modes.y1, palette::ink_muted);
  cv.frame(jpinv.x0, jpinv.y0, jpinv.x1, jpinv.y1, palette::ink_muted);
  legend(cv, x1 + 20.0f, modes.y0 + 6.0f, info);
}

}  // namespace mm::headless

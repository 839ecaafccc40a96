#include "offscreen/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/sim/simulation.hpp"
#include "offscreen/plot_canvas.hpp"
#include "scene/notation.hpp"
#include "scene/palette.hpp"
#include "scene/switching_plots.hpp"
#include "core/util/number_text.hpp"

namespace mm::offscreen {

namespace {

using scene::Layer;
namespace palette = scene::palette;

constexpr float kLine = 1.5f;  // data line width [px]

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
  const auto level_y = [&](int lv) { return p.y1 - (static_cast<float>(lv) + 0.5f) * p.height() / kModeCount; };
  for (int lv = 0; lv < kModeCount; ++lv) {
    cv.line(p.x0, level_y(lv), p.x1, level_y(lv), 1.0f, palette::grid_minor, Layer::Grid);
  }
  for (const ModeInfo& m : kModeTable) {
    cv.text(std::string(1, m.letter), p.x0 - 8.0f, level_y(mode_index(m.mode)), 1.0f, 0.5f, palette::ink);
  }
  if (series.size() == 0) return;
  const auto x_of = [&](double t) { return p.x0 + static_cast<float>(t / t_end) * p.width(); };
  size_t start = 0;
  for (size_t i = 1; i <= series.size(); ++i) {
    if (i < series.size() && series.mode(i) == series.mode(start)) continue;
    const Mode m = series.mode(start);
    const float xa = x_of(series.t(start));
    const float xb = x_of(i < series.size() ? series.t(i) : series.t(i - 1));
    cv.line(xa, level_y(mode_index(m)), xb, level_y(mode_index(m)), 2.5f, scene::mode_color(m), Layer::Robot);
    if (i < series.size()) {
      cv.line(xb, level_y(mode_index(m)), xb, level_y(mode_index(series.mode(i))), 1.0f, palette::ink_muted,
              Layer::Path);
    }
    start = i;
  }
}

// A series as one polyline, thinned to at most four samples per pixel
// column (its first, lowest, highest and last, in time order), each at its
// own time: spikes keep their height and steep stretches stay smooth.
template <class Value>
void series_line(Canvas& cv, const Panel& p, const PlotSeries& series, double t_end, double y_max, Value value) {
  const auto x_of = [&](size_t i) { return p.x0 + static_cast<float>(series.t(i) / t_end) * p.width(); };
  const auto y_of = [&](size_t i) {
    const double v = value(i);
    const double clipped = std::isfinite(v) ? std::clamp(v, 0.0, y_max) : y_max;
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

// y axis from 0 to y_max with ticks, the thresholds (each labelled at its
// right end: scene/switching_plots.hpp), then the series.
template <class Value>
void value_panel(Canvas& cv, const Panel& p, const PlotSeries& series, double t_end, double y_max,
                 const std::vector<scene::PlotLine>& lines, Value value) {
  const double step = nice_step(y_max, 4);
  for (double v = 0.0; v <= y_max * (1.0 + 1e-9); v += step) {
    const float y = p.y1 - static_cast<float>(v / y_max) * p.height();
    cv.line(p.x0, y, p.x1, y, 1.0f, palette::grid_minor, Layer::Grid);
    cv.text(tick_text(v, step), p.x0 - 8.0f, y, 1.0f, 0.5f, palette::ink);
  }
  std::vector<float> label_y(lines.size());
  for (size_t k = 0; k < lines.size(); ++k) {
    const scene::PlotLine& th = lines[k];
    const scene::Color& col = th.reference ? palette::ink_muted : palette::alarm;
    const float y = p.y1 - static_cast<float>(std::min(th.value, y_max) / y_max) * p.height();
    if (th.dashed) {
      cv.dashed(p.x0, p.x1, y, kLine, col, Layer::Path);
    } else {
      cv.line(p.x0, y, p.x1, y, kLine, col, Layer::Path);
    }
    label_y[k] = y;
  }
  // Labels of close lines are pushed apart to one text line each, from the
  // bottom up, in the order of their lines.
  constexpr float kLabelGap = Canvas::kText + 1.0f;
  std::vector<size_t> order(lines.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return label_y[a] > label_y[b]; });
  for (size_t k = 1; k < order.size(); ++k) {
    label_y[order[k]] = std::min(label_y[order[k]], label_y[order[k - 1]] - kLabelGap);
  }
  for (size_t k = 0; k < lines.size(); ++k) {
    cv.text(lines[k].label, p.x1 + 8.0f, label_y[k], 0.0f, 0.5f,
            lines[k].reference ? palette::ink_muted : palette::alarm);
  }
  series_line(cv, p, series, t_end, y_max, value);
}

// The largest finite value of the series, at least `floor`.
template <class Value>
double peak_of(const PlotSeries& series, double floor, Value value) {
  double peak = floor;
  for (size_t i = 0; i < series.size(); ++i) {
    if (std::isfinite(value(i))) peak = std::max(peak, value(i));
  }
  return peak;
}

void legend(Canvas& cv, float x, float y) {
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
  float ry = entry(5, "bound");
  cv.line(x, ry, x + kSwatch, ry, kLine, palette::alarm, Layer::Markers);
  ry = entry(6, "switch");
  cv.dashed(x, x + kSwatch, ry, kLine, palette::alarm, Layer::Markers);
}

// Heights of one robot's block [px].
constexpr float kModeH = 70, kValueH = 110, kGap = 34, kBlockGap = 40, kTop = 52, kBottom = 56;
constexpr float block_height() { return kModeH + 3 * (kGap + kValueH); }

}  // namespace

int plot_height(int robots) {
  const int n = std::max(1, robots);
  return static_cast<int>(kTop + kBottom + n * block_height() + (n - 1) * kBlockGap);
}

void PlotSeries::reserve(std::size_t samples) {
  t_.reserve(samples);
  mode_.reserve(samples);
  jpinv_.reserve(samples);
  d_feas_.reserve(samples);
  abs_align_.reserve(samples);
}

void PlotSeries::record(const Simulation& sim) {
  t_.push_back(sim.time());
  mode_.push_back(sim.mode().mode);
  jpinv_.push_back(static_cast<float>(sim.kinematics().jpinv()));
  d_feas_.push_back(static_cast<float>(sim.kinematics().d_feas));
  abs_align_.push_back(static_cast<float>(std::abs(sim.kinematics().align)));
}

scene::Camera plot_camera(int width, int height) {
  scene::Camera cam;
  cam.width = width;
  cam.height = height;
  cam.pixels_per_meter = 1.0;
  cam.center = Vec2(0.5 * width, 0.5 * height);
  return cam;
}

void build_plot_scene(const std::vector<PlotSeries>& series, const PlotInfo& info, const render::Font& font, int width,
                      int height, scene::Scene& out) {
  out.clear_all();
  out.clear = scene::srgb(0xFFFFFF);
  Canvas cv{height, font, out};
  const double t_end = info.t_end > 0 ? info.t_end : 1.0;
  constexpr float kLeft = 80, kRight = 200;
  const float x1 = static_cast<float>(width) - kRight;
  const double t_step = nice_step(t_end, 10);
  cv.text(info.title, kLeft, 10.0f, 0.0f, 0.0f, palette::ink);

  float y = kTop;
  for (size_t r = 0; r < series.size(); ++r) {
    const PlotSeries& sr = series[r];
    const ControllerParams& c = info.robots.at(r);
    const std::string who = series.size() > 1 ? "robot " + std::to_string(r) + ": " : "";
    const Panel modes{kLeft, y, x1, y + kModeH};
    const Panel jpinv{kLeft, modes.y1 + kGap, x1, modes.y1 + kGap + kValueH};
    const Panel dfeas{kLeft, jpinv.y1 + kGap, x1, jpinv.y1 + kGap + kValueH};
    const Panel align{kLeft, dfeas.y1 + kGap, x1, dfeas.y1 + kGap + kValueH};
    cv.text(who + "mode", kLeft, modes.y0 - 8.0f, 0.0f, 1.0f, palette::ink);
    // The lines and ranges of the switching plots come from their one
    // table (scene/switching_plots.hpp), which the window's panel draws too.
    const std::vector<scene::SwitchingPlot> plots = scene::switching_plots(c);
    const Panel* value_panels[3] = {&jpinv, &dfeas, &align};
    const bool last = r + 1 == series.size();
    for (const Panel* p : {&modes, &jpinv, &dfeas, &align}) {
      time_grid(cv, *p, t_end, t_step, last && p == &align);
    }
    mode_panel(cv, modes, sr, t_end);
    for (size_t k = 0; k < plots.size() && k < 3; ++k) {
      const scene::SwitchingPlot& sp = plots[k];
      const Panel& panel = *value_panels[k];
      cv.text(who + sp.title, kLeft, panel.y0 - 8.0f, 0.0f, 1.0f, palette::ink);
      const auto value = [&](size_t i) {
        switch (sp.quantity) {
          case scene::PlotQuantity::Jpinv:
            return sr.jpinv(i);
          case scene::PlotQuantity::DFeas:
            return sr.d_feas(i);
          case scene::PlotQuantity::AbsAlign:
            break;
        }
        return sr.abs_align(i);
      };
      value_panel(cv, panel, sr, t_end, sp.top(peak_of(sr, 0.0, value)), sp.lines, value);
    }
    for (const Panel* p : {&modes, &jpinv, &dfeas, &align}) {
      cv.frame(p->x0, p->y0, p->x1, p->y1, palette::ink_muted);
    }
    if (r == 0) legend(cv, x1 + 90.0f, modes.y0 + 6.0f);
    y = align.y1 + kBlockGap;
  }
  const float y_axis = y - kBlockGap;
  cv.text("t [s]", 0.5f * (kLeft + x1), y_axis + 28.0f, 0.5f, 0.0f, palette::ink);
}

}  // namespace mm::offscreen

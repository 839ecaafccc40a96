#include "scene/grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "scene/palette.hpp"
#include "scene/shapes.hpp"

namespace mm::scene {

double grid_spacing(double ppm, double min_px) {
  if (!(ppm > 0.0) || !(min_px > 0.0)) return 1.0;  // a degenerate camera: any finite answer
  // Start a decade below the answer and walk up 1, 5, 10, 50, ... (each
  // decade from its exponent, so no rounding accumulates).
  const int e0 = static_cast<int>(std::floor(std::log10(min_px / ppm))) - 1;
  for (int e = e0; e < e0 + 4; ++e) {
    const double d = std::pow(10.0, e);
    if (d * ppm >= min_px) return d;
    if (5.0 * d * ppm >= min_px) return 5.0 * d;
  }
  return std::pow(10.0, e0 + 4);
}

double scale_bar_length(double ppm, double max_px) {
  if (!(ppm > 0.0) || !(max_px > 0.0)) return 1.0;
  double decade = std::pow(10.0, std::floor(std::log10(max_px / ppm)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade * ppm <= max_px) return m * decade;
  }
  return 0.5 * decade;  // only reached through rounding at a decade boundary
}

namespace {

// Lines at k * s for the k whose line lies in [lo, hi]; vertical lines when
// vertical, spanning [a, b] along the other axis.
void add_lines(double s, double lo, double hi, double a, double b, bool vertical, Scene& out) {
  const long k0 = static_cast<long>(std::ceil(lo / s));
  const long k1 = static_cast<long>(std::floor(hi / s));
  for (long k = k0; k <= k1; ++k) {
    const double v = k * s;
    const Vec2 from = vertical ? Vec2(v, a) : Vec2(a, v);
    const Vec2 to = vertical ? Vec2(v, b) : Vec2(b, v);
    const bool major = k % kMajorEvery == 0;
    const Color& c = k == 0 ? palette::grid_axis : major ? palette::grid_major : palette::grid_minor;
    out.capsules.push_back(hairline(from, to, major ? 2.0f : 1.0f, c, Layer::Grid));
  }
}

}  // namespace

void add_grid(const Camera& cam, double min_px, Scene& out) {
  const double s = grid_spacing(cam.pixels_per_meter, min_px);
  const Vec2 lo = cam.to_world({0.0, static_cast<double>(cam.height)});  // bottom-left
  const Vec2 hi = cam.to_world({static_cast<double>(cam.width), 0.0});   // top-right
  add_lines(s, lo.x(), hi.x(), lo.y(), hi.y(), true, out);
  add_lines(s, lo.y(), hi.y(), lo.x(), hi.x(), false, out);
}

void add_scale_bar(const Camera& cam, Scene& out, LabelWriter& labels) {
  const double len = scale_bar_length(cam.pixels_per_meter, kScaleBarMaxPx);
  const float px = static_cast<float>(len * cam.pixels_per_meter);
  const float x0 = kScaleBarMargin, x1 = x0 + px;
  const float y1 = static_cast<float>(cam.height) - kScaleBarMargin, y0 = y1 - 4.0f;
  const float text = kTextSize;
  const float top = y0 - 6.0f - 4.0f - text;  // label above the ticks

  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", len);
  const float tw = text_width_px(std::strlen(buf), text);
  out.screen_rects.push_back({{x0 - 8.0f, top - 6.0f}, {std::max(x1, x0 + tw) + 8.0f, y1 + 8.0f}, palette::panel});
  out.screen_rects.push_back({{x0, y0}, {x1, y1}, palette::ink});
  // End ticks, 2 px wide, narrower than the bar so the bar stays the widest.
  out.screen_rects.push_back({{x0, y0 - 6.0f}, {x0 + 2.0f, y1}, palette::ink});
  out.screen_rects.push_back({{x1 - 2.0f, y0 - 6.0f}, {x1, y1}, palette::ink});
  labels.add(buf, {x0, top}, true, text, palette::ink);
}

}  // namespace mm::scene

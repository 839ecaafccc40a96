// Drawing a chart onto a Scene in pixels from the top-left (y down): each
// item is turned into the world of plot_camera() (y up, 1 unit = 1 px) on
// the way in, and text is placed by its measured box.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "render/font.hpp"
#include "scene/scene.hpp"

namespace mm::offscreen {

// 1, 2 or 5 times a power of ten, giving about `target` intervals.
inline double nice_step(double range, int target) {
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

// A tick's number with as many decimals as its step needs.
inline std::string tick_text(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(v) < 0.5 * step ? 0.0 : v);
  return text;
}

struct Canvas {
  static constexpr float kText = 13.0f;  // label size [px]

  int height;  // [px]
  const render::Font& font;
  scene::Scene& s;

  scene::P2 at(float x, float y) const { return {x, static_cast<float>(height) - y}; }
  // A segment px pixels wide, round-capped.
  void line(float x0, float y0, float x1, float y1, float px, const scene::Color& c, scene::Layer layer) {
    scene::Capsule cap;
    cap.a = at(x0, y0);
    cap.b = at(x1, y1);
    cap.pixel_width = px;
    cap.color = c;
    cap.layer = layer;
    s.capsules.push_back(cap);
  }
  // A horizontal dashed line from x0 to x1 at y.
  void dashed(float x0, float x1, float y, float px, const scene::Color& c, scene::Layer layer) {
    constexpr float kDash = 9.0f, kGap = 6.0f;
    for (float x = x0; x < x1; x += kDash + kGap) line(x, y, std::min(x + kDash, x1), y, px, c, layer);
  }
  // A 1 px outline of the rectangle.
  void frame(float x0, float y0, float x1, float y1, const scene::Color& c) {
    scene::Box b;
    b.c = at(0.5f * (x0 + x1), 0.5f * (y0 + y1));
    b.half = {0.5f * (x1 - x0), 0.5f * (y1 - y0)};
    b.stroke = 1.0f;
    b.color = c;
    b.layer = scene::Layer::Markers;
    s.boxes.push_back(b);
  }
  // ax, ay: 0 left/top, 0.5 centre, 1 right/bottom of the text box at (x, y).
  void text(const std::string& t, float x, float y, float ax, float ay, const scene::Color& c) {
    scene::Label l;
    l.text = t;
    l.at = {x - ax * font.text_width(t, kText), y - ay * font.text_height(t, kText)};
    l.screen = true;
    l.size = kText;
    l.color = c;
    s.labels.push_back(std::move(l));
  }
};

}  // namespace mm::offscreen

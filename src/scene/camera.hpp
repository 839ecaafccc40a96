// Maps world coordinates [m] to pixels and back. Kept apart from the scene,
// so that pan and zoom change nothing but this. Pixels: origin at the
// top-left of the viewport, y down; world: y up.
#pragma once

#include "core/model/types.hpp"

namespace mm::scene {

struct Camera {
  Vec2 center = Vec2::Zero();  // world point at the viewport centre [m]
  double pixels_per_meter = 120.0;
  int width = 1280, height = 720;  // viewport [px]

  Vec2 to_pixels(const Vec2& w) const {
    return {0.5 * width + (w.x() - center.x()) * pixels_per_meter,
            0.5 * height - (w.y() - center.y()) * pixels_per_meter};
  }
  Vec2 to_world(const Vec2& px) const {
    return {center.x() + (px.x() - 0.5 * width) / pixels_per_meter,
            center.y() - (px.y() - 0.5 * height) / pixels_per_meter};
  }
  // Zoom by factor about a pixel, which keeps its world point under it.
  void zoom_about(const Vec2& px, double factor) {
    const Vec2 w = to_world(px);
    pixels_per_meter *= factor;
    center += w - to_world(px);
  }
  void pan_pixels(const Vec2& d) { center += Vec2(-d.x(), d.y()) / pixels_per_meter; }
};

}  // namespace mm::scene

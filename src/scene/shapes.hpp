// Small helpers shared by the scene's drawing files: Eigen -> float points
// and one-line constructors for the draw items.
#pragma once

#include <cmath>

#include "core/model/types.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

inline P2 p2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
inline Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

inline Capsule capsule(const Vec2& a, const Vec2& b, double width, const Color& c, Layer l) {
  Capsule k;
  k.a = p2(a);
  k.b = p2(b);
  k.width = static_cast<float>(width);
  k.color = c;
  k.layer = l;
  return k;
}

inline Capsule hairline(const Vec2& a, const Vec2& b, float px, const Color& c, Layer l) {
  Capsule k = capsule(a, b, 0.0, c, l);
  k.pixel_width = px;
  return k;
}

inline Disc disc(const Vec2& c, double r, const Color& col, Layer l, double stroke = 0.0) {
  return {p2(c), static_cast<float>(r), static_cast<float>(stroke), col, l};
}

// half: half extents [m] along the box's own axes; angle [rad].
inline Box box(const Vec2& c, const Vec2& half, double angle, const Color& col, Layer l, double stroke = 0.0) {
  return {p2(c), p2(half), static_cast<float>(angle), static_cast<float>(stroke), col, l};
}

}  // namespace mm::scene

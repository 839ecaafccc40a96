#include "scene/markers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/manipulability.hpp"
#include "scene/palette.hpp"
#include "scene/shapes.hpp"

namespace mm::scene {

void add_target(const Vec2& p, Scene& out) {
  const double w = 0.015;  // [m]
  const Vec2 dx(kCrosshairHalf, 0.0), dy(0.0, kCrosshairHalf);
  out.capsules.push_back(capsule(p - dx, p + dx, w, palette::target, Layer::Markers));
  out.capsules.push_back(capsule(p - dy, p + dy, w, palette::target, Layer::Markers));
  out.discs.push_back(disc(p, kCrosshairRing, palette::target, Layer::Markers, w));
}

void add_path(const Path& path, Scene& out) {
  if (path.kind == PathKind::Circle) {
    Arc a;
    a.c = p2(path.center);
    a.r = static_cast<float>(path.radius);
    a.a0 = static_cast<float>(path.start_angle);
    a.a1 = static_cast<float>(path.start_angle + 2.0 * std::numbers::pi);
    a.width = 0.015f;
    a.color = palette::path;
    a.layer = Layer::Path;
    out.arcs.push_back(a);
  } else if (path.kind == PathKind::Polyline) {
    const std::size_t m = path.points.size();
    const std::size_t segs = path.loop ? m : (m > 0 ? m - 1 : 0);
    for (std::size_t i = 0; i < segs; ++i) {
      out.capsules.push_back(hairline(path.points[i], path.points[(i + 1) % m], 2.0f, palette::path, Layer::Path));
    }
    for (const Vec2& v : path.points) out.discs.push_back(disc(v, 0.025, palette::path, Layer::Path));
  } else if (path.kind == PathKind::Lemniscate) {
    // One lap as short chords (a lap is at most 2 pi size long: under
    // 5 cm per chord for size <= 1.2 m).
    constexpr int kChords = 160;
    const double lap = path.total_length();
    Vec2 a = point_on_lap(path, 0.0);
    for (int i = 1; i <= kChords; ++i) {
      const Vec2 b = point_on_lap(path, lap * i / kChords);
      out.capsules.push_back(hairline(a, b, 2.0f, palette::path, Layer::Path));
      a = b;
    }
  }
}

void add_push_goal(const PushSpec& push, Scene& out) {
  if (!push.enabled) return;
  Arc a;
  a.c = p2(push.goal);
  a.r = static_cast<float>(std::max(push.tolerance, 0.02));
  a.a0 = 0.0f;
  a.a1 = static_cast<float>(2.0 * std::numbers::pi);
  a.width = 0.012f;
  a.color = palette::prop_edge;
  a.layer = Layer::Path;
  out.arcs.push_back(a);
  const double h = 0.06;  // half length of the cross bars [m]
  out.capsules.push_back(
      hairline(push.goal - Vec2(h, 0), push.goal + Vec2(h, 0), 2.0f, palette::prop_edge, Layer::Path));
  out.capsules.push_back(
      hairline(push.goal - Vec2(0, h), push.goal + Vec2(0, h), 2.0f, palette::prop_edge, Layer::Path));
}

void add_trail(const Ring<TrailPoint>& trail, const Vec2& p_e, double now, double span, Scene& out) {
  const std::size_t n = trail.size();
  constexpr double kMinSegment = 1e-4;  // [m]
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = trail[i].p;
    const Vec2& b = i + 1 < n ? trail[i + 1].p : p_e;
    if ((b - a).squaredNorm() < kMinSegment * kMinSegment) continue;
    const double age = std::clamp((now - trail[i].t) / span, 0.0, 1.0);
    const float alpha = static_cast<float>(0.9 - 0.75 * age);
    out.capsules.push_back(hairline(a, b, 2.5f, with_alpha(palette::trail, alpha), Layer::Trail));
  }
}

void add_manipulability(const Kinematics& k, double scale, Scene& out) {
  const EllipseAxes e = manipulability_axes(k.JJt);
  Ellipse el;
  el.c = p2(k.p_e);
  el.axes = {static_cast<float>(scale * e.major), static_cast<float>(scale * e.minor)};
  el.angle = static_cast<float>(e.angle);
  el.color = palette::ellipse_fill;
  el.layer = Layer::Markers;
  out.ellipses.push_back(el);
  el.stroke = 0.008f;  // [m]
  el.color = palette::ellipse_edge;
  out.ellipses.push_back(el);
}

}  // namespace mm::scene

#include "scene/camera_fit.hpp"

#include "scene/overlay.hpp"

#include <algorithm>
#include <cmath>

namespace mm::scene {

namespace {

struct Bounds {
  Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
  void add(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Vec2& c, double r) {
    add(c - Vec2::Constant(r));
    add(c + Vec2::Constant(r));
  }
};

Bounds content(const Simulation& sim, const WorldSpec* surroundings) {
  const Kinematics& k = sim.kinematics();
  const BodySpec& b = sim.robot_spec().body;
  const Path& path = sim.path();
  Bounds bb;
  // The chassis and wheels fit in a circle about p_m.
  const double body_r =
      std::hypot(std::max(0.5 * b.chassis_length, b.wheel_radius), 0.5 * b.chassis_width + 0.5 * b.wheel_width);
  bb.add(k.p_m, body_r);
  for (int i = 0; i <= sim.robot_spec().robot.n; ++i) bb.add(k.points[i], 0.5 * b.link_width);
  for (int i = 0; i < sim.robot_spec().robot.n; ++i) bb.add(k.link_end[i], 0.5 * b.link_width);  // the tips of a tree
  bb.add(sim.reference().p);
  // [push]: the pushed prop where it starts, and its goal.
  if (surroundings && surroundings->push.enabled) {
    const PushSpec& push = surroundings->push;
    const PropSpec& prop = surroundings->props.at(static_cast<std::size_t>(push.prop));
    bb.add(prop.position, prop.shape == PropShape::Disc ? prop.radius : 0.5 * prop.size.norm());
    bb.add(push.goal, push.tolerance);
  }
  switch (path.kind) {
    case PathKind::SetPoint:
      bb.add(path.target);
      break;
    case PathKind::Circle:
      bb.add(path.center, path.radius);
      break;
    case PathKind::Lemniscate:
      bb.add(path.center, path.size);
      break;
    case PathKind::Polyline:
      for (const Vec2& p : path.points) bb.add(p);
      break;
  }
  return bb;
}

}  // namespace

double overlay_band(int width) {
  if (width <= 0) return kOverlayBand;
  return std::max(kOverlayBand, (overlay_width_px() + kOverlayMargin) / static_cast<double>(width));
}

Camera fit_camera(const Simulation& sim, int width, int height, const WorldSpec* surroundings) {
  const Bounds bb = content(sim, surroundings);
  return fit_camera_box(bb.lo, bb.hi, width, height);
}

Camera fit_camera_box(const Vec2& lo, const Vec2& hi, int width, int height) {
  constexpr double kPad = 0.3;    // [m]
  constexpr double kEdge = 0.05;  // fraction of the viewport kept free on each side
  const Bounds bb{lo, hi};
  const Vec2 size = (bb.hi - bb.lo) + Vec2::Constant(2.0 * kPad);
  const double w = width, h = height;
  const double usable_h = (1.0 - 2.0 * kEdge) * h;
  const double full_w = (1.0 - 2.0 * kEdge) * w;
  const double band_frac = overlay_band(width);
  const double band_w = (1.0 - band_frac - kEdge) * w;

  const double ppm_full = std::min(full_w / size.x(), usable_h / size.y());
  const double ppm_band = std::min(band_w / size.x(), usable_h / size.y());
  const bool band = ppm_band >= 0.85 * ppm_full;

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.pixels_per_meter = std::clamp(band ? ppm_band : ppm_full, kMinPixelsPerMeter, kMaxPixelsPerMeter);
  // The content's centre goes to the centre of the area it was fitted in.
  const double area_cx = band ? 0.5 * (band_frac * w + (1.0 - kEdge) * w) : 0.5 * w;
  const Vec2 mid = 0.5 * (bb.lo + bb.hi);
  cam.center = mid - Vec2((area_cx - 0.5 * w) / cam.pixels_per_meter, 0.0);
  return cam;
}

}  // namespace mm::scene

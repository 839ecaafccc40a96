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

Camera fit_camera(const Simulation& sim, int width, int height, const WorldSpec* surroundings, Vec2* focus_px) {
  const Bounds bb = content(sim, surroundings);
  const bool world = surroundings && (!surroundings->props.empty() || !surroundings->walls.empty());
  const Vec2 block = overlay_block_px(overlay_lines(height, world), height >= kCompactOverlayHeight);
  return fit_camera_box(bb.lo, bb.hi, width, height, block, focus_px);
}

Camera fit_camera_box(const Vec2& lo, const Vec2& hi, int width, int height, const Vec2& block_px, Vec2* focus_px) {
  constexpr double kPad = 0.3;    // [m]
  constexpr double kEdge = 0.05;  // fraction of the viewport kept free on each side
  constexpr double kGap = 8.0;    // [px] between the overlay block and the content
  const Vec2 size = (hi - lo) + Vec2::Constant(2.0 * kPad);
  const double w = width, h = height;
  struct Area {
    double x0, y0, x1, y1;
    double ppm(const Vec2& s) const { return std::min((x1 - x0) / s.x(), (y1 - y0) / s.y()); }
  };
  const double left = kEdge * w, right = (1.0 - kEdge) * w, top = kEdge * h, bottom = (1.0 - kEdge) * h;
  const Area beside{std::max(left, block_px.x() + kGap), top, right, bottom};
  const Area below{left, std::max(top, block_px.y() + kGap), right, bottom};
  const Area whole{left, top, right, bottom};
  // The block leaves no room at all (a frame about its own size): the
  // whole view, under the overlay.
  Area area = beside.ppm(size) >= below.ppm(size) ? beside : below;
  if (!(area.x1 - area.x0 > 16.0 && area.y1 - area.y0 > 16.0)) area = whole;

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.pixels_per_meter = std::clamp(area.ppm(size), kMinPixelsPerMeter, kMaxPixelsPerMeter);
  // The content's centre goes to the centre of the area it was fitted in.
  const Vec2 focus(0.5 * (area.x0 + area.x1), 0.5 * (area.y0 + area.y1));
  const Vec2 mid = 0.5 * (lo + hi);
  cam.center = mid - Vec2((focus.x() - 0.5 * w) / cam.pixels_per_meter, -(focus.y() - 0.5 * h) / cam.pixels_per_meter);
  if (focus_px) *focus_px = focus;
  return cam;
}

}  // namespace mm::scene

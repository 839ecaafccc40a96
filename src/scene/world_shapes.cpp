#include "scene/world_shapes.hpp"

#include <algorithm>

#include "scene/palette.hpp"
#include "scene/shapes.hpp"

namespace mm::scene {

namespace {

void add_wall(const WallSpec& w, bool hit, Scene& out) {
  const Color& c = hit ? palette::wall_hit : palette::wall;
  if (w.shape == WallShape::Segment) {
    out.capsules.push_back(capsule(w.from, w.to, kSegmentWallWidth, c, Layer::Walls));
  } else {
    out.boxes.push_back(box(w.position, 0.5 * w.size, w.angle, c, Layer::Walls));
  }
}

void add_prop(const PropPose& p, Scene& out) {
  const bool lit = p.touching_robot || p.grabbed;
  const Color& edge = lit ? palette::prop_touch : palette::prop_edge;
  const double stroke = lit ? 0.03 : 0.012;  // [m]
  if (p.shape == PropShape::Box) {
    const Vec2 half = 0.5 * p.size;
    out.boxes.push_back(box(p.position, half, p.angle, palette::prop, Layer::Props));
    out.boxes.push_back(box(p.position, half, p.angle, edge, Layer::Props, stroke));
  } else {
    out.discs.push_back(disc(p.position, p.radius, palette::prop, Layer::Props));
    out.discs.push_back(disc(p.position, p.radius, edge, Layer::Props, stroke));
    // A dot towards the body's angle, so that a rolling disc visibly turns
    // (a disc, not a capsule: discs are drawn after the fill).
    out.discs.push_back(disc(p.position + 0.6 * p.radius * unit(p.angle), 0.15 * p.radius, edge, Layer::Props));
  }
}

}  // namespace

bool any_overlap(const WorldSnapshot& w) {
  auto any = [](const std::vector<bool>& v) { return std::find(v.begin(), v.end(), true) != v.end(); };
  return w.chassis_hit || w.ee_hit || any(w.link_hit) || any(w.wall_hit);
}

void add_world(const WorldSnapshot& world, Scene& out) {
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    add_wall(world.walls[i], i < world.wall_hit.size() && world.wall_hit[i], out);
  }
  for (const PropPose& p : world.props) {
    add_prop(p, out);
    if (world.has_grab && p.grabbed) {
      out.capsules.push_back(hairline(p.position, world.grab_target, 2.0f, palette::grab, Layer::Markers));
    }
  }
  if (world.has_grab) out.discs.push_back(disc(world.grab_target, 0.03, palette::grab, Layer::Markers));
}

}  // namespace mm::scene

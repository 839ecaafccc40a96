#include "render/shape_instances.hpp"

#include <array>
#include <cstddef>

namespace mm::render {

namespace {

using scene::Layer;
constexpr size_t kLayers = static_cast<size_t>(Layer::Count);

size_t layer_index(Layer layer) {
  const auto i = static_cast<size_t>(layer);
  return i < kLayers ? i : kLayers - 1;  // an out-of-range layer goes on top
}

ShapeInstance make(ShapeKind kind, float g0, float g1, float g2, float g3, float p0, float p1, const scene::Color& c) {
  return {{g0, g1, g2, g3}, {p0, p1, static_cast<float>(kind), 0.0f}, {c.r, c.g, c.b, c.a}};
}

ShapeInstance make(const scene::Box& b) {
  return make(ShapeKind::Box, b.c.x, b.c.y, b.half.x, b.half.y, b.angle, b.stroke, b.color);
}
ShapeInstance make(const scene::Ellipse& e) {
  return make(ShapeKind::Ellipse, e.c.x, e.c.y, e.axes.x, e.axes.y, e.angle, e.stroke, e.color);
}
ShapeInstance make(const scene::Capsule& c) {
  return make(ShapeKind::Capsule, c.a.x, c.a.y, c.b.x, c.b.y, c.width, c.pixel_width, c.color);
}
ShapeInstance make(const scene::Arc& a) {
  return make(ShapeKind::Arc, a.c.x, a.c.y, a.r, a.width, a.a0, a.a1, a.color);
}
ShapeInstance make(const scene::Disc& d) {
  return make(ShapeKind::Disc, d.c.x, d.c.y, 0.0f, 0.0f, d.r, d.stroke, d.color);
}

template <class Shapes>
void count(const Shapes& shapes, std::array<size_t, kLayers>& n) {
  for (const auto& s : shapes) ++n[layer_index(s.layer)];
}

template <class Shapes>
void place(const Shapes& shapes, std::array<size_t, kLayers>& next, std::vector<ShapeInstance>& out) {
  for (const auto& s : shapes) out[next[layer_index(s.layer)]++] = make(s);
}

}  // namespace

void collect_shapes(const scene::Scene& scene, std::vector<ShapeInstance>& out, std::vector<ShapeRun>& runs) {
  // A counting sort by layer: stable, so within a layer the kinds keep the
  // order in which they are placed below.
  std::array<size_t, kLayers> next{};
  count(scene.boxes, next);
  count(scene.ellipses, next);
  count(scene.capsules, next);
  count(scene.arcs, next);
  count(scene.discs, next);
  size_t total = 0;
  size_t grid_begin = 0, grid_end = 0;
  for (size_t& n : next) {
    if (&n == &next[static_cast<size_t>(Layer::Grid)]) grid_begin = total, grid_end = total + n;
    const size_t start = total;
    total += n;
    n = start;
  }
  out.resize(total);
  place(scene.boxes, next, out);
  place(scene.ellipses, next, out);
  place(scene.capsules, next, out);
  place(scene.arcs, next, out);
  place(scene.discs, next, out);

  runs.clear();
  for (size_t i = 0; i < out.size(); ++i) {
    const ShapeInstance& s = out[i];
    const auto kind = static_cast<ShapeKind>(static_cast<int>(s.param[2]));
    // Only exactly horizontal or vertical hairlines: a line primitive has
    // no anti-aliasing, which only an axis-aligned line can do without.
    const bool line = i >= grid_begin && i < grid_end && kind == ShapeKind::Capsule && s.param[1] > 0.0f &&
                      (s.geom[0] == s.geom[2] || s.geom[1] == s.geom[3]);
    if (runs.empty() || runs.back().kind != kind || runs.back().line != line) {
      runs.push_back({kind, static_cast<std::uint32_t>(i), 0, line});
    }
    ++runs.back().count;
  }
}

}  // namespace mm::render

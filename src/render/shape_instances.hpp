// Scene shapes -> one flat array of instances in drawing order, for a
// single instanced draw (GL blends primitives in submission order, so the
// array order is the stacking order).
//
// Order: by Scene::Layer, back to front; within a layer by kind (boxes,
// ellipses, capsules, arcs, discs: areas under lines under dots), then in
// the order of the scene's vectors.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace mm::render {

enum class ShapeKind : std::uint8_t { Disc = 0, Capsule = 1, Box = 2, Arc = 3, Ellipse = 4 };

// Three vec4 attributes (shaders/shape.vert). World values in metres.
//   kind     geom                     param.x    param.y
//   Disc     c.x c.y - -              r          stroke (0: filled)
//   Capsule  a.x a.y b.x b.y          width      pixel_width (0: use width)
//   Box      c.x c.y half.x half.y    angle      stroke
//   Arc      c.x c.y r width          a0         a1
//   Ellipse  c.x c.y axes.x axes.y    angle      stroke
// param.z is the kind.
struct ShapeInstance {
  float geom[4];
  float param[4];
  float color[4];
};
static_assert(sizeof(ShapeInstance) == 12 * sizeof(float));

inline constexpr int kShapeKinds = 5;

// A stretch of out with one kind: one draw with that kind's program.
// line: axis-aligned hairlines (pixel_width set) of the grid layer, drawn
// as GL_LINES (shaders/line.vert) rather than as capsule quads.
struct ShapeRun {
  ShapeKind kind = ShapeKind::Disc;
  std::uint32_t first = 0, count = 0;
  bool line = false;
};

// Replaces the contents of out and runs (consecutive, covering out in
// order); reuses their capacity, so a steady scene does not allocate.
void collect_shapes(const scene::Scene& scene, std::vector<ShapeInstance>& out, std::vector<ShapeRun>& runs);

}  // namespace mm::render

// The drawing order of shapes, without GL: by layer, then by kind, then in
// the order of the scene's vectors; runs of one kind cover it exactly.
#include "render/shape_instances.hpp"

#include <gtest/gtest.h>

namespace {

using mm::render::collect_shapes;
using mm::render::ShapeInstance;
using mm::render::ShapeKind;
using mm::render::ShapeRun;
using mm::scene::Layer;

ShapeKind kind_of(const ShapeInstance& s) { return static_cast<ShapeKind>(static_cast<int>(s.param[2])); }

mm::scene::Disc disc(float x, Layer layer) {
  mm::scene::Disc d;
  d.c = {x, 0};
  d.r = 0.1f;
  d.layer = layer;
  return d;
}

mm::scene::Box box(float x, Layer layer) {
  mm::scene::Box b;
  b.c = {x, 0};
  b.half = {0.1f, 0.2f};
  b.layer = layer;
  return b;
}

mm::scene::Capsule capsule(float x, Layer layer) {
  mm::scene::Capsule c;
  c.a = {x, 0};
  c.b = {x, 1};
  c.pixel_width = 2;
  c.layer = layer;
  return c;
}

TEST(ShapeInstances, LayerFirstThenKindThenSceneOrder) {
  mm::scene::Scene s;
  s.discs = {disc(1, Layer::Markers), disc(2, Layer::Background), disc(3, Layer::Markers)};
  s.boxes = {box(4, Layer::Markers), box(5, Layer::Grid)};
  s.capsules = {capsule(6, Layer::Background)};
  std::vector<ShapeInstance> out;
  std::vector<ShapeRun> runs;
  collect_shapes(s, out, runs);
  ASSERT_EQ(out.size(), 6u);
  // Background: capsule 6 then disc 2; Grid: box 5; Markers: box 4, discs 1, 3.
  const float expected_x[] = {6, 2, 5, 4, 1, 3};
  const ShapeKind expected_kind[] = {ShapeKind::Capsule, ShapeKind::Disc, ShapeKind::Box,
                                     ShapeKind::Box,     ShapeKind::Disc, ShapeKind::Disc};
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].geom[0], expected_x[i]) << "instance " << i;
    EXPECT_EQ(kind_of(out[i]), expected_kind[i]) << "instance " << i;
  }
}

TEST(ShapeInstances, RunsAreConsecutiveSingleKindAndCoverEverything) {
  mm::scene::Scene s;
  s.discs = {disc(1, Layer::Robot), disc(2, Layer::Path)};
  s.boxes = {box(3, Layer::Robot), box(4, Layer::Robot)};
  s.capsules = {capsule(5, Layer::Path)};
  std::vector<ShapeInstance> out;
  std::vector<ShapeRun> runs;
  collect_shapes(s, out, runs);
  // Path: capsule, disc; Robot: box, box, disc.
  ASSERT_EQ(runs.size(), 4u);
  std::uint32_t next = 0;
  for (const ShapeRun& r : runs) {
    EXPECT_EQ(r.first, next);
    EXPECT_GT(r.count, 0u);
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) EXPECT_EQ(kind_of(out[i]), r.kind);
    next += r.count;
  }
  EXPECT_EQ(next, out.size());
  EXPECT_EQ(runs[2].kind, ShapeKind::Box);
  EXPECT_EQ(runs[2].count, 2u);
}

TEST(ShapeInstances, ParametersFollowTheDocumentedLayout) {
  mm::scene::Scene s;
  mm::scene::Capsule c = capsule(1, Layer::Robot);
  c.width = 0.05f;
  c.color = {0.1f, 0.2f, 0.3f, 0.4f};
  s.capsules = {c};
  mm::scene::Arc a;
  a.c = {1, 2};
  a.r = 0.5f;
  a.width = 0.02f;
  a.a0 = -1;
  a.a1 = 2;
  a.layer = Layer::Markers;
  s.arcs = {a};
  std::vector<ShapeInstance> out;
  std::vector<ShapeRun> runs;
  collect_shapes(s, out, runs);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].geom[3], 1.0f);    // b.y
  EXPECT_EQ(out[0].param[0], 0.05f);  // width [m]
  EXPECT_EQ(out[0].param[1], 2.0f);   // pixel_width
  EXPECT_EQ(out[0].color[3], 0.4f);
  EXPECT_EQ(out[1].geom[2], 0.5f);    // r
  EXPECT_EQ(out[1].geom[3], 0.02f);   // width
  EXPECT_EQ(out[1].param[0], -1.0f);  // a0
  EXPECT_EQ(out[1].param[1], 2.0f);   // a1
}

TEST(ShapeInstances, ASteadySceneReusesTheBuffers) {
  mm::scene::Scene s;
  for (int i = 0; i < 100; ++i) s.capsules.push_back(capsule(static_cast<float>(i), Layer::Trail));
  std::vector<ShapeInstance> out;
  std::vector<ShapeRun> runs;
  collect_shapes(s, out, runs);
  const ShapeInstance* data = out.data();
  const ShapeRun* run_data = runs.data();
  collect_shapes(s, out, runs);
  EXPECT_EQ(out.data(), data);
  EXPECT_EQ(runs.data(), run_data);
}

}  // namespace

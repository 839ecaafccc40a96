// The renderer's pixels, drawn off-screen by OSMesa into a 200 x 100
// viewport at 100 px/m centred on the origin: each primitive covers what its
// distance function says, layers stack in order, colours come out
// sRGB-encoded, text and screen rects land at their pixels, repeated draws
// are identical and a steady scene draws without allocating.
#include "render/gl_renderer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <numbers>

#include "offscreen/osmesa_context.hpp"
#include "render/srgb.hpp"

// Counts operator new while switched on (the no-allocation check).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};
}  // namespace

namespace {
void* counted_new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using mm::scene::Color;
using mm::scene::Layer;
using Rgba = std::array<int, 4>;

constexpr int kW = 200, kH = 100;
const Color kWhite{1, 1, 1, 1}, kBlack{0, 0, 0, 1}, kRed{1, 0, 0, 1}, kBlue{0, 0, 1, 1};

class GlRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<mm::offscreen::OsMesaContext>(kW, kH);
    renderer_ = std::make_unique<mm::render::Renderer>();
    renderer_->init();
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    context_.reset();
  }

  GlRendererTest() {
    camera_.center = mm::Vec2::Zero();
    camera_.pixels_per_meter = 100;
    camera_.width = kW;
    camera_.height = kH;
    scene_.clear = kBlack;
  }

  void draw() {
    renderer_->draw(scene_, camera_);
    renderer_->read_pixels(pixels_);
  }
  // Pixel (x, y) from the top-left, as the camera counts.
  Rgba px(int x, int y) const {
    const size_t i = (static_cast<size_t>(kH - 1 - y) * kW + static_cast<size_t>(x)) * 4;
    return {pixels_[i], pixels_[i + 1], pixels_[i + 2], pixels_[i + 3]};
  }
  // The pixel under a world point [m].
  Rgba at(double x, double y) const {
    const mm::Vec2 p = camera_.to_pixels(mm::Vec2(x, y));
    return px(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
  }

  static inline std::unique_ptr<mm::offscreen::OsMesaContext> context_;
  static inline std::unique_ptr<mm::render::Renderer> renderer_;
  mm::scene::Camera camera_;
  mm::scene::Scene scene_;
  std::vector<std::uint8_t> pixels_;
};

MATCHER_P2(NearColor, expected, tolerance, "") {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(arg[c] - expected[c]) > tolerance) return false;
  }
  return true;
}

TEST_F(GlRendererTest, ClearColourIsSrgbEncoded) {
  scene_.clear = {0.5f, 0.2140f, 0.0f, 1.0f};  // linear
  draw();
  ASSERT_EQ(pixels_.size(), static_cast<size_t>(kW * kH * 4));
  const int r = static_cast<int>(std::lround(255 * mm::render::linear_to_srgb(0.5f)));
  EXPECT_EQ(r, 188);
  EXPECT_THAT(px(0, 0), NearColor(Rgba{188, 128, 0, 255}, 1));
  EXPECT_THAT(px(kW - 1, kH - 1), NearColor(Rgba{188, 128, 0, 255}, 1));
}

TEST_F(GlRendererTest, DiscCoversItsInteriorWithAnAntiAliasedEdge) {
  scene_.discs.push_back({{0.5f, 0.0f}, 0.2f, 0.0f, kWhite, Layer::Robot});
  draw();
  EXPECT_THAT(at(0.5, 0.0), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(at(0.5, 0.15), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(at(0.5, 0.25), NearColor(Rgba{0, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.0, 0.0), NearColor(Rgba{0, 0, 0, 255}, 0));
  // Along a row through the centre the edge goes from 255 to 0 over about a
  // pixel, with at least one pixel in between somewhere on the circle.
  int partial = 0;
  for (int x = 0; x < kW; ++x) {
    for (int y = 0; y < kH; ++y) {
      const int v = px(x, y)[0];
      if (v > 0 && v < 255) ++partial;
    }
  }
  const double circumference_px = 2 * std::numbers::pi * 20;
  EXPECT_GT(partial, circumference_px * 0.5);
  EXPECT_LT(partial, circumference_px * 2.5);
}

TEST_F(GlRendererTest, RingIsHollow) {
  scene_.discs.push_back({{0.0f, 0.0f}, 0.3f, 0.06f, kRed, Layer::Robot});
  draw();
  EXPECT_THAT(at(0.0, 0.0), NearColor(Rgba{0, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.3, 0.0), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(at(-0.3, 0.0), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.0, 0.3 - 0.05), NearColor(Rgba{0, 0, 0, 255}, 0));
}

// Coverage summed down column x [px]: red over black, so red / 255 is the
// coverage of each pixel, and a line's coverage sums to its width.
double covered_rows(const std::function<Rgba(int, int)>& px, int x) {
  double n = 0;
  for (int y = 0; y < kH; ++y) n += px(x, y)[0] / 255.0;
  return n;
}

TEST_F(GlRendererTest, CapsuleWidthInMetresOrInPixels) {
  mm::scene::Capsule metres;
  metres.a = {-0.8f, 0.0f};
  metres.b = {-0.2f, 0.0f};
  metres.width = 0.1f;  // 10 px
  metres.color = kRed;
  mm::scene::Capsule pixels = metres;
  pixels.a = {0.2f, 0.0f};
  pixels.b = {0.8f, 0.0f};
  pixels.pixel_width = 3.0f;  // wins over width
  scene_.capsules = {metres, pixels};
  draw();
  const auto p = [this](int x, int y) { return px(x, y); };
  EXPECT_NEAR(covered_rows(p, 50), 10.0, 0.05);  // x = -0.5 m
  EXPECT_NEAR(covered_rows(p, 150), 3.0, 0.05);  // x = +0.5 m
  // Round caps: covered half a width past the end, not further.
  EXPECT_THAT(at(-0.8 - 0.03, 0.0), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(at(-0.8 - 0.07, 0.0), NearColor(Rgba{0, 0, 0, 255}, 0));
}

TEST_F(GlRendererTest, RotatedBoxFilledAndOutlined) {
  const float quarter = static_cast<float>(std::numbers::pi / 2);
  scene_.boxes.push_back({{-0.5f, 0.0f}, {0.3f, 0.1f}, quarter, 0.0f, kWhite, Layer::Robot});
  scene_.boxes.push_back({{0.5f, 0.0f}, {0.3f, 0.2f}, 0.0f, 0.04f, kWhite, Layer::Robot});
  draw();
  // Turned a quarter: 0.2 m wide, 0.6 m tall.
  EXPECT_THAT(at(-0.5, 0.25), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(at(-0.5 + 0.2, 0.0), NearColor(Rgba{0, 0, 0, 255}, 0));
  // The outline straddles the edge; the inside stays clear.
  EXPECT_THAT(at(0.5, 0.0), NearColor(Rgba{0, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.8, 0.0), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(at(0.5, 0.2), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(at(0.5, -0.2), NearColor(Rgba{255, 255, 255, 255}, 0));
}

TEST_F(GlRendererTest, ArcCoversOnlyItsSweepEitherWay) {
  const float quarter = static_cast<float>(std::numbers::pi / 2);
  mm::scene::Arc ccw{{-0.5f, -0.2f}, 0.25f, 0.0f, quarter, 0.05f, kWhite, Layer::Joints};
  mm::scene::Arc cw{{0.5f, -0.2f}, 0.25f, quarter, 0.0f, 0.05f, kWhite, Layer::Joints};
  scene_.arcs = {ccw, cw};
  draw();
  for (const double cx : {-0.5, 0.5}) {
    const double c45 = 0.25 * std::cos(std::numbers::pi / 4);
    EXPECT_THAT(at(cx + c45, -0.2 + c45), NearColor(Rgba{255, 255, 255, 255}, 0)) << cx;
    EXPECT_THAT(at(cx - 0.25, -0.2), NearColor(Rgba{0, 0, 0, 255}, 0)) << cx;         // 180 deg
    EXPECT_THAT(at(cx, -0.2 - 0.25 + 0.01), NearColor(Rgba{0, 0, 0, 255}, 0)) << cx;  // 270 deg
  }
}

TEST_F(GlRendererTest, EllipseAlongItsAxes) {
  scene_.ellipses.push_back({{0.0f, 0.0f}, {0.6f, 0.2f}, 0.0f, 0.0f, kBlue, Layer::Markers});
  draw();
  EXPECT_THAT(at(0.55, 0.0), NearColor(Rgba{0, 0, 255, 255}, 0));
  EXPECT_THAT(at(0.0, 0.18), NearColor(Rgba{0, 0, 255, 255}, 0));
  EXPECT_THAT(at(0.0, 0.23), NearColor(Rgba{0, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.5, 0.15), NearColor(Rgba{0, 0, 0, 255}, 0));  // outside the curve
}

TEST_F(GlRendererTest, LayerBeatsKindAndKindOrdersWithinALayer) {
  // Within a layer discs come after boxes; a box on a higher layer still
  // covers a disc.
  scene_.boxes.push_back({{-0.5f, 0.0f}, {0.2f, 0.2f}, 0.0f, 0.0f, kRed, Layer::Markers});
  scene_.discs.push_back({{-0.5f, 0.0f}, 0.1f, 0.0f, kBlue, Layer::Background});
  scene_.boxes.push_back({{0.5f, 0.0f}, {0.2f, 0.2f}, 0.0f, 0.0f, kRed, Layer::Robot});
  scene_.discs.push_back({{0.5f, 0.0f}, 0.1f, 0.0f, kBlue, Layer::Robot});
  draw();
  EXPECT_THAT(at(-0.5, 0.0), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(at(0.5, 0.0), NearColor(Rgba{0, 0, 255, 255}, 0));
}

TEST_F(GlRendererTest, StraightAlphaBlendsOverTheBackground) {
  scene_.discs.push_back({{0.0f, 0.0f}, 0.3f, 0.0f, {1, 1, 1, 0.5f}, Layer::Robot});
  draw();
  // Blending happens on the encoded values: half of 255.
  EXPECT_THAT(at(0.0, 0.0), NearColor(Rgba{128, 128, 128, 255}, 1));
}

TEST_F(GlRendererTest, ScreenRectsAndLabelsLandOnTheirPixels) {
  scene_.clear = kWhite;
  scene_.screen_rects.push_back({{10, 20}, {30, 40}, kRed});
  mm::scene::Label label;
  label.text = "Hello";
  label.at = {60, 30};
  label.screen = true;
  label.size = 14;
  label.color = kBlack;
  scene_.labels.push_back(label);
  draw();
  EXPECT_THAT(px(10, 20), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(px(29, 39), NearColor(Rgba{255, 0, 0, 255}, 0));
  EXPECT_THAT(px(9, 25), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(px(30, 25), NearColor(Rgba{255, 255, 255, 255}, 0));
  EXPECT_THAT(px(15, 40), NearColor(Rgba{255, 255, 255, 255}, 0));

  const float w = renderer_->font().text_width("Hello", 14);
  const float h = renderer_->font().line_height(14);
  EXPECT_EQ(w, 35.0f);  // ProggyClean: 7 px a character
  EXPECT_EQ(h, 13.0f);
  int ink_inside = 0, ink_outside = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 40; x < kW; ++x) {
      const bool dark = px(x, y)[0] < 128;
      const bool inside = x >= 60 && x < 60 + w && y >= 30 && y < 30 + h;
      (inside ? ink_inside : ink_outside) += dark ? 1 : 0;
    }
  }
  EXPECT_GT(ink_inside, 40);
  EXPECT_EQ(ink_outside, 0);
}

TEST_F(GlRendererTest, WorldLabelsAreAnchoredAtTheProjectedPoint) {
  scene_.clear = kWhite;
  mm::scene::Label label;
  label.text = "|";
  label.at = {0.2f, 0.1f};  // -> pixel (120, 40)
  label.color = kBlack;
  scene_.labels.push_back(label);
  draw();
  int left = kW, top = kH;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (px(x, y)[0] < 128) {
        left = std::min(left, x);
        top = std::min(top, y);
      }
    }
  }
  EXPECT_GE(left, 120);
  EXPECT_LT(left, 120 + 7);
  EXPECT_GE(top, 40);
  EXPECT_LT(top, 40 + 13);
}

TEST_F(GlRendererTest, LargerLabelsUseTheDoubleSizeFont) {
  EXPECT_EQ(renderer_->font().line_height(26), 26.0f);
  EXPECT_EQ(renderer_->font().text_width("ab", 26), 28.0f);
  EXPECT_EQ(renderer_->font().text_width("ab\ncde", 13), 21.0f);
  EXPECT_EQ(renderer_->font().text_height("ab\ncde", 13), 26.0f);
}

mm::scene::Scene busy_scene() {
  mm::scene::Scene s;
  s.clear = {0.9f, 0.9f, 0.9f, 1};
  for (int i = 0; i < 50; ++i) {
    const float x = -1.0f + 0.04f * static_cast<float>(i);
    s.capsules.push_back({{x, -0.5f}, {x + 0.3f, 0.5f}, 0.01f, 0.0f, {0.2f, 0.3f, 0.8f, 0.7f}, Layer::Trail});
    s.discs.push_back({{x, 0.1f * std::sin(static_cast<float>(i))}, 0.03f, 0.0f, {1, 0.5f, 0, 1}, Layer::Joints});
  }
  s.arcs.push_back({{0, 0}, 0.3f, 0.2f, 2.5f, 0.02f, {0, 0, 0, 0.5f}, Layer::Joints});
  s.ellipses.push_back({{0.3f, 0}, {0.2f, 0.05f}, 0.7f, 0.01f, {0, 0.6f, 0.3f, 1}, Layer::Markers});
  s.boxes.push_back({{-0.3f, 0}, {0.2f, 0.1f}, 0.3f, 0.0f, {0.5f, 0.5f, 0.5f, 1}, Layer::Platform});
  s.screen_rects.push_back({{5, 5}, {90, 40}, {1, 1, 1, 0.8f}});
  s.labels.push_back({"t = 1.234 s\nmode: e", {8, 8}, true, 14, {0, 0, 0, 1}});
  return s;
}

TEST_F(GlRendererTest, RepeatedDrawsAreIdentical) {
  scene_ = busy_scene();
  draw();
  const std::vector<std::uint8_t> first = pixels_;
  scene_.clear = kWhite;
  draw();  // something else in between
  scene_ = busy_scene();
  draw();
  EXPECT_TRUE(first == pixels_);
}

TEST_F(GlRendererTest, ASteadySceneDrawsWithoutAllocating) {
  scene_ = busy_scene();
  for (int i = 0; i < 3; ++i) draw();  // warm-up: buffers reach their size
  g_news = 0;
  g_counting = true;
  for (int i = 0; i < 5; ++i) draw();
  g_counting = false;
  EXPECT_EQ(g_news.load(), 0);
}

}  // namespace

// The camera's framing against what the frame draws over the scene: at
// 640x360, 1000x600, 1280x720 and 1920x1080, with no panel and with a
// docked one (the widths the window and render --panel give it), no body of
// any robot lies under the overlay or legend boxes as the scene draws them,
// or under the panel: at start (and on C, the same fit), and under F, where
// the window keeps the platform at the fit's focus. Every shipped scenario,
// one robot or several.
#include "scene/camera_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/run.hpp"
#include "scene/history.hpp"
#include "scene/notation.hpp"
#include "scene/overlay.hpp"
#include "scene/run_scene.hpp"

namespace mm::scene {
namespace {

struct Circle {
  Vec2 c;
  double r;  // [px]
};

// The robots' bodies as circles in pixels: the chassis and wheels about p_m,
// every joint and link end with half the link's width.
std::vector<Circle> body_pixels(const Run& run, const Camera& cam) {
  std::vector<Circle> out;
  for (int i = 0; i < run.num_robots(); ++i) {
    const Simulation& sim = run.robot(i);
    const Kinematics& k = sim.kinematics();
    const BodySpec& b = sim.robot_spec().body;
    const double chassis =
        std::hypot(std::max(0.5 * b.chassis_length, b.wheel_radius), 0.5 * b.chassis_width + 0.5 * b.wheel_width);
    out.push_back({cam.to_pixels(k.p_m), chassis * cam.pixels_per_meter});
    const double link = 0.5 * b.link_width * cam.pixels_per_meter;
    for (int j = 0; j <= sim.robot_spec().robot.n; ++j) out.push_back({cam.to_pixels(k.points[j]), link});
    for (int j = 0; j < sim.robot_spec().robot.n; ++j) out.push_back({cam.to_pixels(k.link_end[j]), link});
  }
  return out;
}

bool overlaps(const Circle& c, const ScreenRect& r) {
  const double x = std::clamp(c.c.x(), static_cast<double>(r.min.x), static_cast<double>(r.max.x));
  const double y = std::clamp(c.c.y(), static_cast<double>(r.min.y), static_cast<double>(r.max.y));
  return std::hypot(c.c.x() - x, c.c.y() - y) < c.r;
}

TEST(CameraFit, NoRobotBodyUnderTheOverlayOrThePanel) {
  set_notation(Notation::Unicode);
  const int sizes[][2] = {{640, 360}, {1000, 600}, {1280, 720}, {1920, 1080}};
  int checked = 0;
  for (const std::string& name : scenario_names()) {
    const mm::Run run(load_run_arg(name));
    std::vector<History> histories;
    for (int i = 0; i < run.num_robots(); ++i) {
      histories.emplace_back(run.spec().sim.dt);
      histories.back().record(run.robot(i));
    }
    for (const auto& size : sizes) {
      const int w = size[0], h = size[1];
      // No panel; the window's dock (view.hpp: min(400, 0.45 w)); render
      // --panel's (ui/panel.hpp: min(440, 0.36 w)).
      for (const double panel : {0.0, std::min(400.0, 0.45 * w), std::min(440.0, 0.36 * w)}) {
        const int free_w = w - static_cast<int>(std::lround(panel));
        Vec2 focus;
        const Camera cam = fit_run_camera(run, free_w, h, &focus);
        Scene s;
        build_run_scene(run, histories, nullptr, nullptr, cam, {}, s);
        std::vector<ScreenRect> text_boxes;
        for (const ScreenRect& r : s.screen_rects) {
          // The overlay's and the legend's, from the top-left corner down
          // (the scale bar, bottom-left, is not one of them).
          if (r.min.x <= kOverlayMargin + 2.0f && r.min.y < 0.5f * h) text_boxes.push_back(r);
        }
        ASSERT_GE(text_boxes.size(), 1u) << name;
        const std::string where = name + " at " + std::to_string(w) + "x" + std::to_string(h) + ", panel " +
                                  std::to_string(static_cast<int>(panel)) + " px";
        for (const Circle& c : body_pixels(run, cam)) {
          for (const ScreenRect& r : text_boxes) {
            EXPECT_FALSE(overlaps(c, r)) << where << ": body at " << c.c.transpose() << " (r " << c.r
                                         << ") under the box " << r.min.x << "," << r.min.y << " .. " << r.max.x << ","
                                         << r.max.y;
          }
          EXPECT_LE(c.c.x() + c.r, free_w) << where << ": body at " << c.c.transpose() << " under the panel";
          EXPECT_GE(c.c.x() - c.r, 0.0) << where;
          EXPECT_GE(c.c.y() - c.r, 0.0) << where;
          EXPECT_LE(c.c.y() + c.r, h) << where;
        }
        // Under F the window puts p_m (one robot) at the focus, at the
        // fitted zoom (app/app_state.cpp, track_robot): the chassis stays
        // clear there too.
        if (run.num_robots() == 1) {
          Camera follow = cam;
          const Vec2 p_m = run.robot(0).kinematics().p_m;
          const double ppm = cam.pixels_per_meter;
          follow.center = p_m - Vec2((focus.x() - 0.5 * free_w) / ppm, -(focus.y() - 0.5 * h) / ppm);
          const Circle chassis = body_pixels(run, follow).front();
          EXPECT_NEAR(chassis.c.x(), focus.x(), 1e-9);
          for (const ScreenRect& r : text_boxes) EXPECT_FALSE(overlaps(chassis, r)) << where << " (follow)";
          EXPECT_LE(chassis.c.x() + chassis.r, free_w) << where << " (follow)";
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 11 * 4 * 3);
}

// The focus a fit reports is where the framed content's centre lands, and
// it lies outside the overlay block.
TEST(CameraFit, FocusIsWhereTheContentsCentreLands) {
  const Vec2 lo(-1.0, -0.5), hi(2.0, 1.5);
  for (const Vec2& block : {Vec2(300, 250), Vec2(600, 100), Vec2(100, 500)}) {
    Vec2 focus;
    const Camera cam = fit_camera_box(lo, hi, 1000, 600, block, &focus);
    const Vec2 mid = cam.to_pixels(0.5 * (lo + hi));
    EXPECT_NEAR(mid.x(), focus.x(), 1e-9);
    EXPECT_NEAR(mid.y(), focus.y(), 1e-9);
    // The content's box in pixels clears the block on one side.
    const Vec2 a = cam.to_pixels(lo), b = cam.to_pixels(hi);
    EXPECT_TRUE(std::min(a.x(), b.x()) >= block.x() || std::min(a.y(), b.y()) >= block.y()) << block.transpose();
  }
}

}  // namespace
}  // namespace mm::scene

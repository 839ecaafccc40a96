// The cooperative scene (src/scene/coop_scene.hpp): the robot whose
// sections the panel shows is framed, round its own platform and no other,
// and its label says "(panel)"; without a panel robot nothing is framed.
#include "scene/coop_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/run_loader.hpp"
#include "core/sim/run.hpp"
#include "scene/camera_fit.hpp"
#include "scene/palette.hpp"
#include "scene/run_scene.hpp"

namespace mm::scene {
namespace {

bool same(const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }

// The capsules in ink on the markers layer: the panel robot's frame.
std::vector<Capsule> frame_sides(const Scene& s) {
  std::vector<Capsule> out;
  for (const Capsule& c : s.capsules) {
    if (c.layer == Layer::Markers && same(c.color, palette::ink)) out.push_back(c);
  }
  return out;
}

int labels_with(const Scene& s, const std::string& text) {
  int n = 0;
  for (const Label& l : s.labels) n += l.text.find(text) != std::string::npos ? 1 : 0;
  return n;
}

TEST(CoopScene, ThePanelRobotIsFramedAndLabelled) {
  const mm::Run run(load_run_arg("coop_bar"));
  ASSERT_EQ(run.num_robots(), 2);
  std::vector<History> histories;
  for (int i = 0; i < run.num_robots(); ++i) histories.emplace_back(run.spec().sim.dt);
  const Camera cam = fit_run_camera(run, 1000, 600);

  Scene none;
  build_coop_scene(run, histories, nullptr, cam, none);
  EXPECT_TRUE(frame_sides(none).empty());
  EXPECT_EQ(labels_with(none, "(panel)"), 0);

  for (int chosen = 0; chosen < run.num_robots(); ++chosen) {
    Scene s;
    SceneOptions opt;
    opt.panel_robot = chosen;
    build_run_scene(run, histories, nullptr, nullptr, cam, opt, s);
    const std::vector<Capsule> sides = frame_sides(s);
    ASSERT_EQ(sides.size(), 4u) << "robot " << chosen;
    // Round the chosen platform: every corner nearer to its p_m than to the
    // other's, and outside its chassis.
    const Vec2 mine = run.robot(chosen).kinematics().p_m, other = run.robot(1 - chosen).kinematics().p_m;
    const BodySpec& b = run.robot(chosen).robot_spec().body;
    for (const Capsule& c : sides) {
      const Vec2 corner(c.a.x, c.a.y);
      EXPECT_LT((corner - mine).norm(), (corner - other).norm()) << "robot " << chosen;
      EXPECT_GT((corner - mine).norm(), 0.5 * std::hypot(b.chassis_length, b.chassis_width)) << "robot " << chosen;
    }
    EXPECT_EQ(labels_with(s, "robot " + std::to_string(chosen) + " (panel)"), 1);
    EXPECT_EQ(labels_with(s, "(panel)"), 1);
  }
}

}  // namespace
}  // namespace mm::scene

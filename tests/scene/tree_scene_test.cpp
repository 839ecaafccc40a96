// The dual arm's draw list against its geometry computed from the state
// alone: each link from its parent's end, the shoulders' limit arcs about
// the torso's direction, a hand on each tip, the operational point between
// them, and a camera that frames both hands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "scene/camera_fit.hpp"
#include "scene/history.hpp"
#include "scene/palette.hpp"
#include "scene/robot_shapes.hpp"
#include "scene/scene_builder.hpp"

namespace mm::scene {
namespace {

constexpr double kTol = 1e-6;  // [m]: positions go through float

bool near(const P2& p, const Vec2& v) { return std::abs(p.x - v.x()) <= kTol && std::abs(p.y - v.y()) <= kTol; }

const Capsule* find_capsule(const Scene& s, Layer l, const Vec2& a, const Vec2& b) {
  for (const Capsule& c : s.capsules) {
    if (c.layer == l && near(c.a, a) && near(c.b, b)) return &c;
  }
  return nullptr;
}

int discs_at(const Scene& s, Layer l, const Vec2& c) {
  return static_cast<int>(
      std::count_if(s.discs.begin(), s.discs.end(), [&](const Disc& d) { return d.layer == l && near(d.c, c); }));
}

// Joint origins, link ends and link angles from the state, walking each
// joint's path from the root (no Kinematics).
struct Geometry {
  std::vector<Vec2> origin, end;
  std::vector<double> angle, base;  // link angle, and the angle of the link it sits on [rad]
};
Geometry geometry(const Robot& r, const State& s) {
  Geometry g;
  for (int i = 0; i < r.n; ++i) {
    std::vector<int> path;
    for (int j = i; j >= 0; j = r.parent[j]) path.insert(path.begin(), j);
    Vec2 p(s.x - r.joint_offset * std::sin(s.theta), s.y + r.joint_offset * std::cos(s.theta));
    double a = s.theta, before = s.theta;
    for (int j : path) {
      before = a;
      if (j == i) g.origin.push_back(p);
      if (r.joints[j].type == JointType::Revolute) a += s.q[j];
      p += (r.joints[j].length + (r.joints[j].type == JointType::Prismatic ? s.q[j] : 0.0)) *
           Vec2(std::cos(a), std::sin(a));
    }
    g.end.push_back(p);
    g.angle.push_back(a);
    g.base.push_back(before);
  }
  return g;
}

struct TreeRun {
  explicit TreeRun(const char* name) : sim(load_scenario_arg(name)), hist(sim.sim_params().dt, {}) {
    hist.record(sim);
    for (int i = 0; i < 2500; ++i) {  // into the first p interval
      sim.step();
      hist.record(sim);
    }
  }
  Scene build() {
    Scene s;
    build_scene(sim, hist, nullptr, fit_camera(sim, 1280, 720), {}, s);
    return s;
  }
  Simulation sim;
  History hist;
};

TEST(TreeScene, LinksHangFromTheirParentsEnd) {
  TreeRun run("dual_arm");
  const Scene s = run.build();
  const Robot& r = run.sim.robot_spec().robot;
  const Geometry g = geometry(r, run.sim.state());
  for (int i = 0; i < r.n; ++i) {
    EXPECT_NE(find_capsule(s, Layer::Robot, g.origin[i], g.end[i]), nullptr) << "link " << i + 1;
  }
  // Both shoulders sit on the torso's end.
  EXPECT_LT((g.origin[1] - g.end[0]).norm(), 1e-12);
  EXPECT_LT((g.origin[3] - g.end[0]).norm(), 1e-12);
}

TEST(TreeScene, ShoulderArcsTurnWithTheTorso) {
  TreeRun run("dual_arm");
  const Scene s = run.build();
  const Robot& r = run.sim.robot_spec().robot;
  const Geometry g = geometry(r, run.sim.state());
  for (int i : {1, 2, 3, 4}) {
    const Joint& j = r.joints[i];
    // The arc of joint i spans [base + min, base + max]: base is the angle
    // of the link it sits on (the torso for both shoulders).
    const auto arc = std::find_if(s.arcs.begin(), s.arcs.end(), [&](const Arc& a) {
      return a.layer == Layer::Joints && near(a.c, g.origin[i]) &&
             std::abs(wrap_angle(a.a0 - (g.base[i] + j.min))) < 1e-5;
    });
    EXPECT_NE(arc, s.arcs.end()) << "joint " << i + 1;
  }
}

TEST(TreeScene, HandsAndOperationalPointAreMarked) {
  TreeRun run("dual_arm");
  const Scene s = run.build();
  const Robot& r = run.sim.robot_spec().robot;
  const Geometry g = geometry(r, run.sim.state());
  const Vec2 mid = 0.5 * (g.end[2] + g.end[4]);
  ASSERT_LT((run.sim.kinematics().p_e - mid).norm(), 1e-12);
  for (int tip : {2, 4}) {
    EXPECT_EQ(discs_at(s, Layer::Joints, g.end[tip]), 1) << "hand of joint " << tip + 1;
    EXPECT_NE(find_capsule(s, Layer::Joints, g.end[tip], mid), nullptr) << "line from hand " << tip + 1;
  }
  // p_e: a dark disc with a light centre; nothing marks the inner joints' ends as hands.
  EXPECT_EQ(discs_at(s, Layer::Joints, mid), 2);
  EXPECT_EQ(discs_at(s, Layer::Joints, g.end[1]), 2) << "the left elbow: a joint disc and its centre";
}

TEST(TreeScene, CameraFramesBothHands) {
  Simulation sim(load_scenario_arg("dual_arm"));
  const Camera cam = fit_camera(sim, 1280, 720);
  const Geometry g = geometry(sim.robot_spec().robot, sim.state());
  for (int tip : {2, 4}) {
    const Vec2 px = cam.to_pixels(g.end[tip]);
    EXPECT_GT(px.x(), 0.0);
    EXPECT_LT(px.x(), 1280.0);
    EXPECT_GT(px.y(), 0.0);
    EXPECT_LT(px.y(), 720.0);
  }
}

}  // namespace
}  // namespace mm::scene

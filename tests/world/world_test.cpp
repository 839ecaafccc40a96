// The Box2D world against the model: the robot bodies track the sim's pose,
// push props without changing the sim, flag the walls they cross, and
// props can be dragged.
#include "world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

Scenario paper_with(const std::string& extra) {
  return load_scenario_text(std::string(default_scenario_text()) + "\n" + extra, "inline.toml");
}

double angle_error(double a, double b) { return std::abs(wrap_angle(a - b)); }

struct TrackingError {
  double position = 0.0;  // [m]
  double angle = 0.0;     // [rad]
  double length = 0.0;    // prismatic link shapes [m]
};

// Worst pose error of every robot body against the model, over `steps` sim
// steps with the world advanced after each.
TrackingError track(const Scenario& sc, long steps) {
  Simulation sim(sc);
  World world(sc);
  const Robot& robot = sc.robot;
  TrackingError worst;
  auto compare = [&] {
    const Kinematics& k = sim.kinematics();
    const BodyPose platform = world.platform_pose();
    worst.position = std::max(worst.position, (platform.position - k.p_m).norm());
    worst.angle = std::max(worst.angle, angle_error(platform.angle, sim.state().theta));
    for (int i = 0; i < robot.n; ++i) {
      const bool slides = robot.joints[i].type == JointType::Prismatic;
      const BodyPose link = world.link_pose(i);
      const Vec2 origin = slides ? k.points[i + 1] : k.points[i];
      worst.position = std::max(worst.position, (link.position - origin).norm());
      worst.angle = std::max(worst.angle, angle_error(link.angle, std::atan2(k.link_dir[i].y(), k.link_dir[i].x())));
      const double length = slides ? robot.joints[i].length + sim.state().q[i] : robot.joints[i].length;
      worst.length = std::max(worst.length, std::abs(std::abs(world.link_length(i)) - length));
    }
    worst.position = std::max(worst.position, (world.ee_pose().position - k.p_e).norm());
  };
  compare();
  for (long s = 0; s < steps; ++s) {
    sim.step();
    world.advance(sim);
    compare();
  }
  return worst;
}

TEST(WorldTracking, PaperScenarioBodiesFollowTheModelFor60s) {
  const TrackingError e = track(load_scenario_arg(""), 60000);
  RecordProperty("max_position_error_m", std::to_string(e.position));
  RecordProperty("max_angle_error_rad", std::to_string(e.angle));
  EXPECT_LT(e.position, 1e-4);
  EXPECT_LT(e.angle, 1e-4);
  EXPECT_LT(e.length, 1e-5);
  std::printf("paper_3r: max position error %.3g m, angle %.3g rad\n", e.position, e.angle);
}

TEST(WorldTracking, PrismaticLinkFollowsItsChangingLength) {
  const Scenario sc = load_scenario_arg("prismatic_4");
  ASSERT_EQ(sc.robot.joints[1].type, JointType::Prismatic);
  const TrackingError e = track(sc, 60000);
  EXPECT_LT(e.position, 1e-4);
  EXPECT_LT(e.angle, 1e-4);
  EXPECT_LT(e.length, 1e-5);  // the shape is refitted within 1e-6 m plus float rounding
  std::printf("prismatic_4: max position error %.3g m, angle %.3g rad, length %.3g m\n", e.position, e.angle, e.length);
}

TEST(WorldTracking, PrismaticJointActuallySlides) {
  // Guards the test above: it means something only if q2 moves.
  const Scenario sc = load_scenario_arg("prismatic_4");
  Simulation sim(sc);
  double lo = sim.state().q[1], hi = lo;
  for (int s = 0; s < 30000; ++s) {
    sim.step();
    lo = std::min(lo, sim.state().q[1]);
    hi = std::max(hi, sim.state().q[1]);
  }
  EXPECT_GT(hi - lo, 0.05);
}

// A light disc just off the straight EE path from (2, 2) to the target (0, 0).
const char* kDiscInPath = R"(
[[props]]
shape = "disc"
radius = 0.1
x = 1.25
y = 1.15
density = 0.5
)";

TEST(WorldProps, PropInTheEePathIsPushedAndTheSimIsUnchanged) {
  const Scenario sc = paper_with(kDiscInPath);
  Simulation sim(sc), alone(sc);
  World world(sc);
  const Vec2 start = world.snapshot().props.at(0).position;
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  bool touched = false;
  long differing = 0;
  for (long s = 0; s < steps; ++s) {
    sim.step();
    alone.step();
    world.advance(sim);
    touched = touched || world.snapshot().props[0].touching_robot;
    if (sim.kinematics().p_e != alone.kinematics().p_e) ++differing;
  }
  const WorldSnapshot snap = world.snapshot();
  const Vec2 end = snap.props[0].position;
  EXPECT_TRUE(touched);
  EXPECT_GT((end - start).norm(), 0.1) << "prop at " << end.transpose();
  EXPECT_GT((end - world.ee_pose().position).norm(), 0.1 + world.ee_radius());
  EXPECT_FALSE(snap.props[0].touching_robot);
  EXPECT_EQ(differing, 0);  // the model is the truth: the world never feeds back
}

TEST(WorldProps, ResetPutsPropsBackAndTheRobotOnTheSim) {
  const Scenario sc = paper_with(kDiscInPath);
  Simulation sim(sc);
  World world(sc);
  for (int s = 0; s < 5000; ++s) {
    sim.step();
    world.advance(sim);
  }
  ASSERT_GT((world.snapshot().props[0].position - sc.world.props[0].position).norm(), 0.01);
  sim.reset();
  world.reset(sim);
  const WorldSnapshot snap = world.snapshot();
  EXPECT_LT((snap.props[0].position - sc.world.props[0].position).norm(), 1e-6);
  EXPECT_EQ(snap.overlap_steps, 0);
  EXPECT_LT((world.platform_pose().position - sim.kinematics().p_m).norm(), 1e-6);
  EXPECT_LT((world.ee_pose().position - sim.kinematics().p_e).norm(), 1e-6);
}

// Runs the scenario to its duration; per wall, whether it was ever hit.
struct WallRun {
  std::vector<bool> ever_hit;
  bool link_or_ee_hit = false;
  long overlap_steps = 0;
};
WallRun run_walls(const Scenario& sc) {
  Simulation sim(sc);
  World world(sc);
  WallRun run;
  run.ever_hit.assign(sc.world.walls.size(), false);
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long s = 0; s < steps; ++s) {
    sim.step();
    world.advance(sim);
    const WorldSnapshot snap = world.snapshot();
    for (std::size_t w = 0; w < snap.wall_hit.size(); ++w) run.ever_hit[w] = run.ever_hit[w] || snap.wall_hit[w];
    for (bool hit : snap.link_hit) run.link_or_ee_hit = run.link_or_ee_hit || hit;
    run.link_or_ee_hit = run.link_or_ee_hit || snap.ee_hit;
  }
  run.overlap_steps = world.snapshot().overlap_steps;
  return run;
}

const char* kFarWall = R"(
[[walls]]
from = [50.0, 50.0]
to = [51.0, 50.0]
)";

TEST(WorldWalls, WallAcrossTheEePathIsFlagged) {
  // Wall 0 far away, wall 1 square across the EE's path at (1.2, 1.2).
  const WallRun run = run_walls(paper_with(std::string(kFarWall) + R"(
[[walls]]
from = [0.8, 1.6]
to = [1.6, 0.8]
)"));
  EXPECT_GT(run.overlap_steps, 0);
  EXPECT_FALSE(run.ever_hit[0]);
  EXPECT_TRUE(run.ever_hit[1]);
  EXPECT_TRUE(run.link_or_ee_hit);
}

TEST(WorldWalls, FarWallIsNeverFlagged) {
  const WallRun run = run_walls(paper_with(kFarWall));
  EXPECT_EQ(run.overlap_steps, 0);
  EXPECT_FALSE(run.ever_hit[0]);
  EXPECT_FALSE(run.link_or_ee_hit);
}

// A 2R robot at the origin facing +x: its chassis spans x in [-0.25, 0.25],
// y in [-0.2, 0.2]; the arm reaches forward, to x > 0.
Scenario still_robot_with_wall(double wall_x) {
  return load_scenario_text(R"(
[platform]
[[joints]]
type = "revolute"
length = 0.7
[[joints]]
type = "revolute"
length = 0.7
q0 = 1.5
[target]
x = 1.0
y = 0.5
[[walls]]
from = [)" + std::to_string(wall_x) +
                                R"(, -1.0]
to = [)" + std::to_string(wall_x) +
                                R"(, 1.0]
)",
                            "inline.toml");
}

TEST(WorldWalls, OverlapIsExactNotWithinBox2dSkin) {
  // 1.5 cm behind the chassis: clear, though within the 2 cm that
  // Box2D's polygon skins would add up to.
  const WorldSnapshot clear = World(still_robot_with_wall(-0.265)).snapshot();
  EXPECT_FALSE(clear.wall_hit[0]);
  EXPECT_FALSE(clear.chassis_hit);
  // 5 mm into the chassis.
  const WorldSnapshot hit = World(still_robot_with_wall(-0.245)).snapshot();
  EXPECT_TRUE(hit.wall_hit[0]);
  EXPECT_TRUE(hit.chassis_hit);
  EXPECT_FALSE(hit.link_hit[0]);
  EXPECT_FALSE(hit.link_hit[1]);
  EXPECT_FALSE(hit.ee_hit);
}

TEST(WorldPicking, PropIsFoundDraggedAndReleased) {
  const Scenario sc = paper_with(R"(
[[props]]
shape = "box"
size = [0.3, 0.2]
x = 3.5
y = 0.5
)");
  Simulation sim(sc);
  World world(sc);
  EXPECT_EQ(world.prop_at(Vec2(3.5, 0.5)), 0);
  EXPECT_EQ(world.prop_at(Vec2(3.64, 0.59)), 0);  // inside, near a corner
  EXPECT_FALSE(world.prop_at(Vec2(3.5, 0.65)).has_value());
  EXPECT_FALSE(world.prop_at(Vec2(10.0, 10.0)).has_value());

  const Vec2 target(4.0, 0.5);
  world.grab(0, Vec2(3.5, 0.5));
  world.drag_to(target);
  ASSERT_TRUE(world.snapshot().has_grab);
  EXPECT_TRUE(world.snapshot().props[0].grabbed);
  EXPECT_LT((world.snapshot().grab_target - target).norm(), 1e-6);
  for (int s = 0; s < 1000; ++s) world.advance(sim);  // the sim paused for 1 s
  const Vec2 pulled = world.snapshot().props[0].position;
  EXPECT_LT((pulled - target).norm(), 0.05) << "prop at " << pulled.transpose();

  world.release();
  EXPECT_FALSE(world.snapshot().has_grab);
  EXPECT_FALSE(world.snapshot().props[0].grabbed);
  world.drag_to(Vec2(5.0, 0.5));  // no joint: no pull
  for (int s = 0; s < 1000; ++s) world.step_only(sc.sim.dt);
  EXPECT_LT((world.snapshot().props[0].position - pulled).norm(), 0.02);
}

TEST(WorldPicking, NearestCentreWinsWhenPropsOverlap) {
  const World world(paper_with(R"(
[[props]]
shape = "box"
size = [0.3, 0.3]
x = 3.5
y = 0.5
[[props]]
shape = "disc"
radius = 0.15
x = 3.6
y = 0.5
)"));
  EXPECT_EQ(world.prop_at(Vec2(3.58, 0.5)), 1);
  EXPECT_EQ(world.prop_at(Vec2(3.52, 0.5)), 0);
}

}  // namespace
}  // namespace mm

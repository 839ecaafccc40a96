// Saving and reopening a scenario restores it exactly, live edits included.
#include "core/io/scenario_writer.hpp"

#include <gtest/gtest.h>

#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/run.hpp"

namespace mm {
namespace {

void expect_same_robot(const RobotSpec& a, const RobotSpec& b) {
  ASSERT_EQ(a.robot.n, b.robot.n);
  EXPECT_EQ(a.robot.joint_offset, b.robot.joint_offset);
  for (int i = 0; i < a.robot.n; ++i) {
    EXPECT_EQ(a.robot.joints[i].type, b.robot.joints[i].type);
    EXPECT_EQ(a.robot.joints[i].length, b.robot.joints[i].length);
    EXPECT_EQ(a.robot.joints[i].min, b.robot.joints[i].min);
    EXPECT_EQ(a.robot.joints[i].max, b.robot.joints[i].max);
  }
  EXPECT_EQ(a.robot.parent, b.robot.parent);
  EXPECT_EQ(a.robot.ee_tips, b.robot.ee_tips);
  EXPECT_EQ(a.robot.tree.active, b.robot.tree.active);
  EXPECT_EQ(a.robot.tree.tip, b.robot.tree.tip);
  EXPECT_EQ(a.robot.A, b.robot.A);
  EXPECT_EQ(a.robot.b, b.robot.b);
  EXPECT_EQ(a.initial.x, b.initial.x);
  EXPECT_EQ(a.initial.y, b.initial.y);
  EXPECT_EQ(a.initial.theta, b.initial.theta);
  EXPECT_EQ(a.initial.q, b.initial.q);
  const ControllerParams &p = a.controller, &q = b.controller;
  for (auto f : {&ControllerParams::rho, &ControllerParams::rho_switch, &ControllerParams::eps_e,
                 &ControllerParams::eps_e_switch, &ControllerParams::delta_m_switch, &ControllerParams::eps_m,
                 &ControllerParams::eps_m_switch, &ControllerParams::delta_p, &ControllerParams::dtau_t,
                 &ControllerParams::k_e, &ControllerParams::v_e_max, &ControllerParams::k_m, &ControllerParams::w_p,
                 &ControllerParams::k_assist, &ControllerParams::u_v_max, &ControllerParams::u_w_max}) {
    EXPECT_EQ(p.*f, q.*f);
  }
  EXPECT_EQ(p.platform_assist, q.platform_assist);
  EXPECT_EQ(p.predictive_switch, q.predictive_switch);
  EXPECT_EQ(p.u_q_max, q.u_q_max);
  EXPECT_EQ(p.q_star, q.q_star);
  EXPECT_EQ(a.body.chassis_length, b.body.chassis_length);
  EXPECT_EQ(a.body.link_width, b.body.link_width);
}

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  expect_same_robot(a, b);
  EXPECT_EQ(a.path.kind, b.path.kind);
  if (a.path.kind == PathKind::SetPoint) {
    EXPECT_EQ(a.path.target, b.path.target);
  }
  if (a.path.kind == PathKind::Circle) {
    EXPECT_EQ(a.path.center, b.path.center);
    EXPECT_EQ(a.path.radius, b.path.radius);
    EXPECT_EQ(a.path.start_angle, b.path.start_angle);
  }
  if (a.path.kind != PathKind::SetPoint) {
    EXPECT_EQ(a.path.speed, b.path.speed);
  }
  if (a.path.kind == PathKind::Polyline) {
    EXPECT_EQ(a.path.points, b.path.points);
  }
  if (a.path.kind == PathKind::Lemniscate) {
    EXPECT_EQ(a.path.center, b.path.center);
    EXPECT_EQ(a.path.size, b.path.size);
    EXPECT_EQ(a.path.angle, b.path.angle);
  }
  EXPECT_EQ(a.path.laps, b.path.laps);
  EXPECT_EQ(a.sim.dt, b.sim.dt);
  EXPECT_EQ(a.sim.duration, b.sim.duration);
  EXPECT_EQ(a.sim.tolerance, b.sim.tolerance);
  ASSERT_EQ(a.world.props.size(), b.world.props.size());
  for (size_t i = 0; i < a.world.props.size(); ++i) {
    EXPECT_EQ(a.world.props[i].position, b.world.props[i].position);
    EXPECT_EQ(a.world.props[i].size, b.world.props[i].size);
    EXPECT_EQ(a.world.props[i].density, b.world.props[i].density);
    EXPECT_EQ(a.world.props[i].name, b.world.props[i].name);
  }
  EXPECT_EQ(a.world.push.enabled, b.world.push.enabled);
  EXPECT_EQ(a.world.push.prop, b.world.push.prop);
  EXPECT_EQ(a.world.push.goal, b.world.push.goal);
  EXPECT_EQ(a.world.push.tolerance, b.world.push.tolerance);
  EXPECT_EQ(a.world.push.press, b.world.push.press);
  EXPECT_EQ(a.world.push.target_speed, b.world.push.target_speed);
  ASSERT_EQ(a.world.walls.size(), b.world.walls.size());
  for (size_t i = 0; i < a.world.walls.size(); ++i) {
    EXPECT_EQ(a.world.walls[i].from, b.world.walls[i].from);
    EXPECT_EQ(a.world.walls[i].size, b.world.walls[i].size);
  }
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, ShippedScenarioReadsBackExactly) {
  const Scenario a = load_scenario_arg(GetParam());
  const Scenario b = load_scenario_text(scenario_to_toml(a), "saved.toml");
  expect_same(a, b);
}

INSTANTIATE_TEST_SUITE_P(Shipped, RoundTrip,
                         ::testing::Values("paper_3r", "prismatic_4", "props_walls", "pr_arm", "dual_arm",
                                           "linear_limits"));

// A tree made with --set (the right arm moved onto the left shoulder's
// link, the op point on one hand) is written with its parents and tips and
// reads back as the same tree; a chain is written without either key.
TEST(RoundTripTree, ParentsAndTipsFromSetReadBack) {
  const Scenario a = load_scenario_arg("dual_arm", {{"joints.4.parent", "2"}, {"ee.tips", "[5]"}});
  ASSERT_EQ(a.robot.parent[3], 1);
  ASSERT_EQ(a.robot.ee_tips, 1u << 4);
  const std::string text = scenario_to_toml(a);
  EXPECT_NE(text.find("parent = 2"), std::string::npos) << text;
  EXPECT_NE(text.find("tips = [5]"), std::string::npos) << text;
  expect_same(a, load_scenario_text(text, "saved.toml"));

  const std::string chain = scenario_to_toml(load_scenario_arg("paper_3r"));
  EXPECT_EQ(chain.find("parent"), std::string::npos);
  EXPECT_EQ(chain.find("[ee]"), std::string::npos);
}
INSTANTIATE_TEST_SUITE_P(ShippedPathsAndPush, RoundTrip,
                         ::testing::Values("path_circle", "path_figure8", "obstacle_push"));

TEST(ScenarioWriter, LiveEditsAndAwkwardNumbersSurvive) {
  Scenario a = load_scenario_arg("paper_3r");
  a.controller.rho_switch = 3.0 + 1.0 / 3.0;  // not a short decimal
  a.controller.k_m = 2.0;
  a.controller.platform_assist = true;
  a.robot.joints[1].min = -1.9;
  a.controller.u_q_max[2] = 0.1 + 0.2;
  a.path.target = Vec2(-1.0 / 7.0, 1e-17);
  a.name = "with \"quotes\" \\ and backslash";
  const std::string text = scenario_to_toml(a);
  expect_same(a, load_scenario_text(text, "saved.toml"));
}

TEST(ScenarioWriter, PathsReadBackExactly) {
  Scenario a = load_scenario_arg("paper_3r");
  a.path.kind = PathKind::Circle;
  a.path.center = Vec2(0.5, -0.25);
  a.path.radius = 1.25;
  a.path.speed = 0.3;
  a.path.start_angle = 0.7;
  expect_same(a, load_scenario_text(scenario_to_toml(a), "saved.toml"));
  a.path.kind = PathKind::Polyline;
  a.path.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1.5)};
  a.path.loop = true;
  const Scenario b = load_scenario_text(scenario_to_toml(a), "saved.toml");
  expect_same(a, b);
  EXPECT_TRUE(b.path.loop);
  EXPECT_EQ(b.path.points[2], Vec2(1, 1.5));
  a.path.kind = PathKind::Lemniscate;
  a.path.center = Vec2(0.1, 1.0 / 3.0);
  a.path.size = 0.75;
  a.path.angle = -0.4;
  a.path.laps = 2.5;
  const Scenario c = load_scenario_text(scenario_to_toml(a), "saved.toml");
  expect_same(a, c);
  EXPECT_EQ(c.path.laps, 2.5);
}

// A cooperative scenario saved (the window's Save) reads back to the same
// run: every robot, grasp and pose, and the edits in force.
TEST(RunWriter, CooperativeScenariosReadBackExactly) {
  for (const char* name : {"coop_bar", "coop_triangle"}) {
    const RunSpec a = load_run_arg(name, {{"robots.1.controller.rho_switch", "3.75"}});
    const std::string text = run_to_toml(a);
    const RunSpec b = load_run_text(text, "saved.toml");
    ASSERT_TRUE(b.cooperative()) << name;
    ASSERT_EQ(b.num_robots(), a.num_robots()) << name;
    EXPECT_EQ(b.robots[1].controller.rho_switch, 3.75) << name;
    EXPECT_EQ(b.transport->grasps, a.transport->grasps) << name;
    EXPECT_EQ(b.transport->object_path.speed, a.transport->object_path.speed) << name;
    EXPECT_EQ(b.transport->object.mass, a.transport->object.mass) << name;
    for (int i = 0; i < a.num_robots(); ++i) {
      expect_same_robot(a.robots[static_cast<std::size_t>(i)], b.robots[static_cast<std::size_t>(i)]);
    }
    EXPECT_EQ(run_to_toml(b), text) << name << ": writing what was read changes nothing";
    mm::Run ra(a), rb(b);
    for (int k = 0; k < 4000; ++k) {
      ra.step();
      rb.step();
    }
    for (int i = 0; i < a.num_robots(); ++i) EXPECT_EQ(ra.robot(i).state().q, rb.robot(i).state().q) << name;
    EXPECT_EQ(ra.path_s(), rb.path_s()) << name;
  }
}

TEST(RunWriter, OneRobotIsItsScenario) {
  const RunSpec a = load_run_arg("paper_3r");
  EXPECT_EQ(run_to_toml(a), scenario_to_toml(load_scenario_arg("paper_3r")));
}

}  // namespace
}  // namespace mm

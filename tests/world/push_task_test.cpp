// The [push] task: the obstacle_push scenario pushes its box to the goal
// with every guarantee kept; the task's target is continuous; bad [push]
// keys are refused naming the key.
#include "world/push_task.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <string>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/robot_monitor.hpp"
#include "support/guarantee_checker.hpp"
#include "support/run_binary.hpp"

namespace mm {
namespace {

TEST(PushTask, ObstaclePushBringsThePropToItsGoalWithEveryGuarantee) {
  const Scenario sc = load_scenario_arg("obstacle_push");
  ASSERT_TRUE(sc.world.push.enabled);
  Simulation sim(sc);
  World world(sc);
  std::optional<PushTask> push = PushTask::from(sc.world);
  ASSERT_TRUE(push.has_value());
  testing::GuaranteeChecker check(sc);
  RobotMonitor monitor;
  check.observe(sim);
  monitor.observe(sim);
  const Vec2 start = world.prop_pose(sc.world.push.prop).position;
  double max_target_step = 0.0;
  bool touched = false;
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long k = 0; k < steps; ++k) {
    const Vec2 before = sim.reference().p;
    sim.step();
    world.advance(sim);
    push->update(sim, world);
    check.observe(sim);
    monitor.observe(sim);
    max_target_step = std::max(max_target_step, (sim.reference().p - before).norm());
    for (const PropPose& p : world.snapshot().props) touched |= p.touching_robot;
  }
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_TRUE(touched) << "the robot never touched the prop";
  const Vec2 end = world.prop_pose(sc.world.push.prop).position;
  EXPECT_GT((end - start).norm(), 0.5) << "the prop hardly moved";
  EXPECT_LE((end - sc.world.push.goal).norm(), sc.world.push.tolerance);
  EXPECT_EQ(push->phase(), PushTask::Phase::Done);
  // The set-point moves at most target_speed * dt per step (+ rounding).
  EXPECT_LE(max_target_step, sc.world.push.target_speed * sc.sim.dt * (1 + 1e-9));
  RobotSummary summary = monitor.summary();
  EXPECT_TRUE(summary.converged);
  push->report(world, summary);
  EXPECT_TRUE(summary.converged);
  EXPECT_NEAR(summary.push_distance, (end - sc.world.push.goal).norm(), 1e-12);
}

// The same run, through the binary: the summary says converged and gives
// the prop's distance to its goal.
TEST(PushTask, RunSummaryReportsThePropDistance) {
  const test::RunResult r = test::run_binary(MMSIM_HEADLESS_BIN, {"run", "obstacle_push", "--summary", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"converged\": true"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"push_distance\": null"), std::string::npos) << r.out;
}

// With a goal out of its reach in the time given, the run does not count
// as converged even though the EE rests at its target.
TEST(PushTask, RunIsNotConvergedUnlessThePropIsAtItsGoal) {
  const test::RunResult r =
      test::run_binary(MMSIM_HEADLESS_BIN, {"run", "obstacle_push", "--duration", "3", "--summary", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"converged\": false"), std::string::npos) << r.out;
}

struct BadPush {
  std::vector<Override> sets;
  std::string key;       // InputError::key()
  std::string mentions;  // part of the message
};

// Short test names and messages: the override, not the object's bytes.
void PrintTo(const BadPush& b, std::ostream* os) { *os << b.sets.front().key << "=" << b.sets.front().value; }

class PushKeys : public ::testing::TestWithParam<BadPush> {};

TEST_P(PushKeys, AreRefusedNamingTheKey) {
  const BadPush& c = GetParam();
  try {
    load_scenario_arg("obstacle_push", c.sets);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Bad, PushKeys,
                         ::testing::Values(BadPush{{{"push.prop", "\"barel\""}}, "push.prop", "did you mean 'barrel'"},
                                           BadPush{{{"push.prop", "3"}}, "push.prop", "expected a string"},
                                           BadPush{{{"push.goal", "[1.0, nan]"}}, "push.goal.1", "finite"},
                                           BadPush{{{"push.goal", "[1.0]"}}, "push.goal", "[x, y]"},
                                           BadPush{{{"push.tolerance", "-0.1"}}, "push.tolerance", "> 0"},
                                           BadPush{{{"push.press", "0.5"}}, "push.press", "<= 0.1"},
                                           BadPush{{{"push.target_speed", "1.5"}}, "push.target_speed", "v_e_max"},
                                           BadPush{{{"push.gaol", "[0, 0]"}}, "push.gaol", "did you mean 'goal'"},
                                           BadPush{{{"props.0.name", "\"crate\""}}, "push.prop", "'crate'"}),
                         [](const ::testing::TestParamInfo<BadPush>& info) {
                           std::string name = info.param.sets.front().key;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name + "_" + std::to_string(info.index);
                         });

// Through the binary: exit 2 and one message naming the key.
TEST(PushKeys, BinaryExitsTwoNamingTheKey) {
  const test::RunResult r =
      test::run_binary(MMSIM_HEADLESS_BIN, {"run", "obstacle_push", "--set", "push.prop=nope", "--summary", "json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("push.prop"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace mm

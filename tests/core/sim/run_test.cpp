// A single-robot scenario as the N = 1 run: the same steps as its
// Simulation alone, and the loader's kinds. Then whole cooperative runs of the shipped scenarios, checked from outside
// at every step: each robot by the single-robot guarantee checker ((10), (11), the EE hold in m and p, the mode
// sequences, bounds and continuity), the grasp distances, and the cooperative Remark 3 rule with its own account of
// where each robot's transitions stand.
#include "core/sim/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/run_loader.hpp"
#include "support/guarantee_checker.hpp"

namespace mm {
namespace {

RunSpec load(const std::string& name, const std::vector<Override>& sets = {}) {
  RunSpec c = load_run_arg(name, sets);
  if (!c.cooperative()) throw std::runtime_error(name + " is not a cooperative scenario");
  return c;
}

double ee_distance(const Run& sim, int i, int j) {
  return (sim.robot(i).kinematics().p_e - sim.robot(j).kinematics().p_e).norm();
}

// Where one robot's transition stands, from its observed modes only.
struct TransitionWatch {
  Mode last = Mode::E;
  Mode t_from = Mode::E;
  long t_steps = 0;  // steps since t began
  // True at a step (before it is taken) when the path may advance over it:
  // in e, or in the first half of a t that came from e.
  bool allows_path(const ModeState& m, long half_steps) {
    if (m.mode == Mode::T && last != Mode::T) {
      t_from = last;
      t_steps = 0;
    } else if (m.mode == Mode::T) {
      ++t_steps;
    }
    last = m.mode;
    return m.mode == Mode::E || (m.mode == Mode::T && t_from == Mode::E && t_steps < half_steps);
  }
};

struct RunResult {
  double max_stretch = 0.0;
  double max_hold_drift = 0.0;  // EE motion while s stood still [m]
  long steps_held = 0;          // steps over which s stood still
  long steps_advanced = 0;
  int robots_leaving_e = 0;  // robots that were ever outside e
  long p_steps = 0;          // steps any robot spent in p
};

RunResult run_checked(const RunSpec& scenario, double duration) {
  mm::Run sim(scenario);
  const int n = sim.num_robots();
  std::vector<std::unique_ptr<testing::GuaranteeChecker>> checkers;
  for (const RobotSpec& r : scenario.robots)
    checkers.push_back(std::make_unique<testing::GuaranteeChecker>(r, scenario.sim));
  std::vector<double> d0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d0.push_back(ee_distance(sim, i, j));
  std::vector<TransitionWatch> watch(static_cast<std::size_t>(n));
  std::vector<bool> left_e(static_cast<std::size_t>(n), false);
  std::vector<Vec2> held_at(static_cast<std::size_t>(n));
  bool holding = false;
  RunResult out;

  const long steps = std::lround(duration / scenario.sim.dt);
  for (long k = 0; k <= steps; ++k) {
    for (int i = 0; i < n; ++i) checkers[static_cast<std::size_t>(i)]->observe(sim.robot(i));
    std::size_t pair = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        out.max_stretch = std::max(out.max_stretch, std::abs(ee_distance(sim, i, j) - d0[pair++]));
    for (int i = 1; i < n; ++i) EXPECT_EQ(sim.robot(i).path_s(), sim.robot(0).path_s()) << "one path parameter";
    if (k == steps) break;

    bool all_allow = true;
    for (int i = 0; i < n; ++i) {
      const Simulation& r = sim.robot(i);
      const long half = std::max(1L, std::lround(r.robot_spec().controller.dtau_t / scenario.sim.dt));
      all_allow = watch[static_cast<std::size_t>(i)].allows_path(r.mode(), half) && all_allow;
      if (r.mode().mode != Mode::E) left_e[static_cast<std::size_t>(i)] = true;
      if (r.mode().mode == Mode::P) ++out.p_steps;
    }
    const double s_before = sim.path_s();
    if (!all_allow && !holding) {
      for (int i = 0; i < n; ++i) held_at[static_cast<std::size_t>(i)] = sim.robot(i).kinematics().p_e;
    }
    holding = !all_allow;
    sim.step();
    if (!all_allow) {
      EXPECT_EQ(sim.path_s(), s_before) << "s moved at t = " << sim.time() << " while a robot was outside e";
      ++out.steps_held;
      for (int i = 0; i < n; ++i) {
        out.max_hold_drift =
            std::max(out.max_hold_drift, (sim.robot(i).kinematics().p_e - held_at[static_cast<std::size_t>(i)]).norm());
      }
    } else if (sim.path_s() > s_before) {
      ++out.steps_advanced;
    }
  }
  for (int i = 0; i < n; ++i) {
    const testing::GuaranteeChecker& c = *checkers[static_cast<std::size_t>(i)];
    EXPECT_TRUE(c.violations().empty()) << "robot " << i << ": " << c.report();
    out.robots_leaving_e += left_e[static_cast<std::size_t>(i)] ? 1 : 0;
  }
  EXPECT_TRUE(sim.path_finished());
  const Pose2& end = scenario.transport->object_path.poses.back();
  for (int i = 0; i < n; ++i) {
    const Simulation& r = sim.robot(i);
    EXPECT_EQ(r.mode().mode, Mode::E) << "robot " << i;
    EXPECT_LE((r.kinematics().p_e - object_point(end, scenario.transport->grasps[static_cast<std::size_t>(i)])).norm(),
              scenario.sim.tolerance)
        << "robot " << i << " is not on its grasp point at the end of the path";
  }
  return out;
}

class ShippedCoopScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedCoopScenario, CarriesTheObjectToTheEndWithoutStretchingTheGrasp) {
  const RunSpec scenario = load(GetParam());
  const RunResult r = run_checked(scenario, scenario.sim.duration);
  EXPECT_LE(r.max_stretch, 1e-3) << "an EE-EE distance changed";
  // The scenario exercises the rule: some robot leaves e, the path both
  // advances and is held, and while held every EE stays (within tracking).
  EXPECT_GE(r.robots_leaving_e, 1);
  EXPECT_GT(r.steps_held, 0);
  EXPECT_GT(r.steps_advanced, 0);
  EXPECT_LE(r.max_hold_drift, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Assets, ShippedCoopScenario, ::testing::Values("coop_bar", "coop_triangle"));

// With a faster path and a smaller rho', the robots leave e more often;
// the guarantees and the grasp hold all the same.
TEST(TransportRun, FasterPathAndEarlierSwitchesKeepTheGrasp) {
  const RunSpec scenario =
      load("coop_bar", {parse_override("object_path.speed=0.2"), parse_override("robots.0.controller.rho_switch=3.0"),
                        parse_override("robots.1.controller.rho_switch=3.0")});
  const RunResult r = run_checked(scenario, scenario.sim.duration);
  EXPECT_LE(r.max_stretch, 1e-3);
  EXPECT_EQ(r.robots_leaving_e, 2);
}

// With q1* = 0.4 rad robot 0's arm at q* lies near its platform's axle line,
// so its m stretches run into p (the platform turns about the first joint):
// the EE hold in p and the grasp hold all the same, and the run converges.
TEST(TransportRun, PlatformTurnsInPKeepTheGrasp) {
  const RunSpec scenario = load("coop_bar", {parse_override("robots.0.joints.1.q_star=0.4")});
  const RunResult r = run_checked(scenario, 120.0);
  EXPECT_GT(r.p_steps, 0) << "p never ran";
  EXPECT_LE(r.max_stretch, 1e-3);
  EXPECT_LE(r.max_hold_drift, 1e-4);
}

TEST(TransportRun, FittedPoseIsTheReferenceAtTheStart) {
  const mm::Run sim(load("coop_triangle"));
  const Pose2 fit = sim.fitted_pose(), ref = sim.reference_pose();
  EXPECT_LE((fit.p - ref.p).norm(), 2e-4);
  EXPECT_LE(std::abs(fit.phi - ref.phi), 2e-4);
}

TEST(TransportRun, ResetReturnsToTheFirstState) {
  mm::Run sim(load("coop_bar"));
  const Vec2 ee0 = sim.robot(1).kinematics().p_e;
  for (int k = 0; k < 3000; ++k) sim.step();
  ASSERT_GT(sim.path_s(), 0.0);
  sim.reset();
  EXPECT_EQ(sim.path_s(), 0.0);
  EXPECT_EQ(sim.step_count(), 0);
  EXPECT_EQ(sim.robot(1).kinematics().p_e, ee0);
}

// N = 1 is the single-robot code path, not a copy of it: state, mode and
// controls equal, bit for bit, those of a Simulation stepped alone.
TEST(SingleRobotRun, StepsExactlyAsItsSimulation) {
  for (const char* name : {"paper_3r", "path_circle", "dual_arm"}) {
    const RunSpec spec = load_run_arg(name);
    ASSERT_EQ(spec.num_robots(), 1) << name;
    ASSERT_FALSE(spec.cooperative()) << name;
    mm::Run run(spec);
    Simulation alone(load_scenario_arg(name));
    for (int k = 0; k < 6000; ++k) {
      run.step();
      alone.step();
    }
    const Simulation& r = run.robot(0);
    EXPECT_EQ(r.step_count(), alone.step_count()) << name;
    EXPECT_EQ(r.state().q, alone.state().q) << name;
    EXPECT_EQ(r.state().x, alone.state().x) << name;
    EXPECT_EQ(r.state().theta, alone.state().theta) << name;
    EXPECT_EQ(r.mode().mode, alone.mode().mode) << name;
    EXPECT_EQ(r.controls().u_q, alone.controls().u_q) << name;
    EXPECT_EQ(r.path_s(), alone.path_s()) << name;
    EXPECT_EQ(run.headline_mode(), r.mode().mode) << name;
  }
}

TEST(RunLoader, TellsTheKindOfFileFromItsText) {
  const RunSpec single = load_run_arg("paper_3r");
  EXPECT_EQ(single.num_robots(), 1);
  EXPECT_FALSE(single.transport.has_value());
  EXPECT_EQ(single.sim.dt, load_scenario_arg("paper_3r").sim.dt);
  const RunSpec coop = load_run_arg("coop_triangle");
  EXPECT_EQ(coop.num_robots(), 3);
  ASSERT_TRUE(coop.transport.has_value());
  EXPECT_EQ(coop.transport->grasps.size(), 3u);
  // --set reaches a robot of a cooperative file as robots.I.KEY.
  const RunSpec edited = load_run_arg("coop_triangle", {{"robots.2.controller.rho_switch", "3.9"}});
  EXPECT_EQ(edited.robots[2].controller.rho_switch, 3.9);
  EXPECT_NE(edited.robots[1].controller.rho_switch, 3.9);
}

// Robots that do not share a transport run apart: each follows its own
// reference, and each advances as it would alone.
TEST(RunOfIndependentRobots, EachRobotStepsAsIfAlone) {
  RunSpec spec = load_run_arg("paper_3r");
  const RunSpec circle = load_run_arg("path_circle");
  spec.robots.push_back(circle.robots.front());
  spec.references.push_back(circle.references.front());
  mm::Run run(spec);
  Simulation a(spec.robots[0], spec.references[0], spec.sim), b(spec.robots[1], spec.references[1], spec.sim);
  for (int k = 0; k < 3000; ++k) {
    run.step();
    a.step();
    b.step();
  }
  EXPECT_EQ(run.robot(0).state().q, a.state().q);
  EXPECT_EQ(run.robot(1).state().q, b.state().q);
  EXPECT_EQ(run.robot(1).path_s(), b.path_s());
  EXPECT_EQ(run.transport(), nullptr);
}

// A run built by hand must give each robot its reference: the robots and
// the references are two lists of one length, and the run says when not.
TEST(RunSpecShape, OneReferencePerRobotOrARefusal) {
  RunSpec spec = load_run_arg("paper_3r");
  ASSERT_EQ(spec.references.size(), spec.robots.size());
  spec.robots.push_back(spec.robots.front());
  try {
    mm::Run run(spec);
    FAIL() << "a run of 2 robots with 1 reference was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 robots, 1 references"), std::string::npos) << e.what();
  }
  spec.references.push_back(spec.references.front());
  EXPECT_NO_THROW(mm::Run{spec});
  const RunSpec coop = load_run_arg("coop_bar");
  EXPECT_EQ(coop.references.size(), coop.robots.size());
}

}  // namespace
}  // namespace mm

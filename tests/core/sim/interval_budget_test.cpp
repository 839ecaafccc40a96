// The chattering rule (src/core/sim/interval_budget.hpp): the loader's dry
// run, the sweep's own-run check, and the count they share.
#include "core/sim/interval_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/sim/simulation.hpp"
#include "core/study/sample_run.hpp"

namespace mm {
namespace {

// paper_3r with q2 held to +-0.3 rad around q2* = 1.5 and a target the arm
// cannot reach without the platform: e reaches a limit quickly, m brings the
// arm back, and the cycle repeats (37 e, m and p intervals in 60 s).
std::vector<Override> chattering_sets() {
  return {
      {"joints.1.min", "1.2"}, {"joints.1.max", "1.8"}, {"target.x", "-4"}, {"target.y", "3"}, {"sim.duration", "60"}};
}

// e, m and p intervals, as the run monitor counts them (its own code).
int monitor_intervals(const Scenario& s) {
  Simulation sim(s);
  RobotMonitor monitor;
  monitor.observe(sim);
  const long steps = std::lround(s.sim.duration / s.sim.dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    monitor.observe(sim);
  }
  const RobotSummary sum = monitor.summary();
  EXPECT_GT(sum.intervals[static_cast<int>(Mode::T)], 0) << "the run should have transitions";
  return sum.intervals[static_cast<int>(Mode::E)] + sum.intervals[static_cast<int>(Mode::M)] +
         sum.intervals[static_cast<int>(Mode::P)];
}

TEST(IntervalBudget, CountsEMAndPIntervalsAsTheMonitorDoes) {
  const Scenario s = load_scenario_arg("paper_3r");
  const IntervalCount n = count_mode_intervals(s);
  EXPECT_EQ(n.intervals, monitor_intervals(s));
  EXPECT_DOUBLE_EQ(n.window, s.sim.duration);  // 20 s, under the 60 s window
  EXPECT_TRUE(n.finite);
  EXPECT_FALSE(n.over());
}

TEST(IntervalBudget, CountsOnlyTheFirstSixtySeconds) {
  Scenario s = load_scenario_arg("paper_3r", chattering_sets(), DryRun::Skip);
  s.sim.duration = 120.0;
  const IntervalCount n = count_mode_intervals(s);
  EXPECT_DOUBLE_EQ(n.window, kIntervalWindow);
  s.sim.duration = kIntervalWindow;
  EXPECT_EQ(n.intervals, monitor_intervals(s));
}

TEST(IntervalBudget, LoaderRefusesAChatteringRunNamingEverySet) {
  try {
    (void)load_scenario_arg("paper_3r", chattering_sets());
    FAIL() << "a run with more than 30 intervals in 60 s was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("paper_3r.toml (with --set joints.1.min=1.2 --set joints.1.max=1.8"), std::string::npos)
        << what;
    EXPECT_NE(what.find("the run chatters: "), std::string::npos) << what;
    EXPECT_NE(what.find("more than 30"), std::string::npos) << what;
  }
  // Without the dry run it loads, and it does chatter: the refusal is not
  // a false alarm.
  const Scenario s = load_scenario_arg("paper_3r", chattering_sets(), DryRun::Skip);
  EXPECT_GT(monitor_intervals(s), kMaxModeIntervals);
}

TEST(IntervalBudget, TheMessagesHintWorks) {
  std::vector<Override> sets = chattering_sets();
  sets.push_back({"controller.platform_assist", "true"});
  const Scenario s = load_scenario_arg("paper_3r", sets);
  EXPECT_LE(monitor_intervals(s), kMaxModeIntervals);
}

TEST(IntervalBudget, ASweepRejectsAChatteringSampleFromItsOwnRun) {
  study::SampleSetup setup;
  setup.run = single_robot_run(load_scenario_arg("paper_3r", chattering_sets(), DryRun::Skip));
  const study::SampleResult r = study::run_sample(setup, std::nullopt);
  EXPECT_TRUE(r.rejected);
  EXPECT_NE(r.reason.find("the run chatters: "), std::string::npos) << r.reason;
  // A 20 s sample of the same set stays under the budget and is kept.
  const study::SampleResult short_run = study::run_sample(setup, 20.0);
  EXPECT_FALSE(short_run.rejected) << short_run.reason;
}

TEST(IntervalBudget, EveryShippedSingleRobotScenarioIsUnderTheBudget) {
  for (const char* name : {"paper_3r", "dual_arm", "linear_limits", "path_circle", "path_figure8", "pr_arm",
                           "prismatic_4", "props_walls"}) {
    const Scenario s = load_scenario_arg(name, {}, DryRun::Skip);
    const IntervalCount n = count_mode_intervals(s);
    EXPECT_FALSE(n.over()) << name << ": " << n.intervals;
    EXPECT_EQ(n.intervals, monitor_intervals(s)) << name;
  }
}

}  // namespace
}  // namespace mm

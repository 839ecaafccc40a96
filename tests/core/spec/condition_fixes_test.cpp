// The fixes of failed load-time conditions (src/core/spec/condition_fixes.hpp):
// check --fix's plan on parameter sets near the edge of what the loader
// accepts, over the 3R, PR, RPRR and 8-joint robots. Every refused set it
// fixes must load as the file it writes, run, and keep every guarantee
// under the independent checker (tests/support/guarantee_checker.hpp).
#include "core/spec/condition_fixes.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <random>

#include "core/io/scenario_writer.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/util/input_error.hpp"
#include "support/edge_draw.hpp"
#include "support/guarantee_checker.hpp"
#include "support/sanitizer.hpp"

namespace mm {
namespace {

struct Tally {
  int refused = 0, fixed = 0, unfixable = 0, broken = 0;
  std::string first_failure;
};

void fix_family(const std::string& name, int want_fixed, std::uint64_t seed, Tally& all) {
  const Scenario base = testing::base_of(name);
  std::mt19937_64 rng(seed);
  Tally t;
  for (int attempt = 0; attempt < 60 * want_fixed && t.fixed < want_fixed; ++attempt) {
    std::vector<Override> sets = testing::draw_edge(base, rng);
    sets.push_back({"sim.duration", "20"});
    Scenario sc;
    try {
      sc = testing::load_with(name, sets, LoadFor::Check);
    } catch (const InputError&) {
      continue;  // a rule other than the conditions (q0 outside its limits, say)
    }
    const ConditionInputs in = condition_inputs(sc);
    if (errors_pass(in.evaluate())) continue;
    ++t.refused;
    const FixPlan plan = plan_fix(in);
    if (!plan.fixed) {
      if (std::getenv("MMSIM_SHOW_UNFIXED") && t.unfixable < 4) {
        std::cout << name << ":";
        for (const Condition& c : plan.result.evaluate()) {
          if (!c.ok && c.severity == Severity::Error) std::cout << " " << c.id << " (" << c.detail << ")";
        }
        std::cout << "\n  changes:";
        for (const Fix& f : plan.changes) std::cout << " " << fix_text(f, true);
        std::cout << "\n  elsewhere:";
        for (const Fix& f : plan.elsewhere) std::cout << " " << fix_text(f, true);
        std::cout << "\n";
      }
      ++t.unfixable;
      continue;
    }
    for (const Fix& f : plan.changes) EXPECT_TRUE(fixable_key(f.key)) << f.key;
    ++t.fixed;
    Scenario fixed = sc;
    fixed.controller = plan.result.params;
    // As check --fix writes it: the file must load, with every rule.
    Scenario loaded;
    try {
      loaded = load_scenario_text(scenario_to_toml(fixed), "<fixed>");
    } catch (const InputError& e) {
      ADD_FAILURE() << name << " attempt " << attempt << ": the fixed file is refused: " << e.what();
      continue;
    }
    Simulation sim(loaded);
    testing::GuaranteeChecker check(loaded);
    RobotMonitor monitor;
    check.observe(sim);
    monitor.observe(sim);
    const long steps = std::lround(loaded.sim.duration / loaded.sim.dt);
    for (long k = 0; k < steps; ++k) {
      sim.step();
      check.observe(sim);
      monitor.observe(sim);
    }
    if (!check.violations().empty() || !monitor.summary().guarantees_kept()) {
      ++t.broken;
      if (t.first_failure.empty()) {
        t.first_failure = name + " attempt " + std::to_string(attempt) + ": " + check.report();
      }
    }
  }
  std::cout << "  " << name << ": " << t.refused << " refused, " << t.fixed << " fixed, " << t.unfixable
            << " not fixable by controller keys and q*, " << t.broken << " fixed runs broke a guarantee\n";
  EXPECT_EQ(t.fixed, want_fixed) << name << ": too few fixed sets to test";
  EXPECT_EQ(t.broken, 0) << t.first_failure;
  all.fixed += t.fixed;
}

TEST(ConditionFixes, EveryFixedSetLoadsRunsAndKeepsEveryGuarantee) {
  const int per_robot = testing::under_sanitizer() ? 10 : 50;
  Tally all;
  fix_family("paper_3r", per_robot, 21, all);
  fix_family("pr_arm", per_robot, 22, all);
  fix_family("prismatic_4", per_robot, 23, all);
  fix_family("mix8", per_robot, 24, all);
  if (!testing::under_sanitizer()) {
    EXPECT_GE(all.fixed, 200);
  }
}

// A value rounded inward passes; the value in force is the default when
// the key was not written; a fix outside the controller and q* is named,
// not applied.
TEST(ConditionFixes, TheTextNamesDefaultsAndTheDirection) {
  const Fix lower{"controller.delta_m_switch", 0.05, 0.047, false};
  EXPECT_EQ(fix_text(lower, false), "controller.delta_m_switch <= 0.047 (default 0.05)");
  EXPECT_EQ(fix_text(lower, true, "robots.0."), "robots.0.controller.delta_m_switch <= 0.047");
  const Fix flag{"controller.predictive_switch", 1.0, 0.0, true};
  EXPECT_EQ(fix_text(flag, false), "controller.predictive_switch = false (default true)");
  EXPECT_EQ(fix_text({"sim.dt", 0.01, 0.002, false}, true, "robots.1."), "sim.dt <= 0.002");
  EXPECT_TRUE(fixable_key("controller.rho"));
  EXPECT_TRUE(fixable_key("joints.3.q_star"));
  EXPECT_FALSE(fixable_key("joints.3.max"));
  EXPECT_FALSE(fixable_key("joints.3.q0"));
  EXPECT_FALSE(fixable_key("sim.dt"));
}

// q0 within eps^e of a limit: only q0, eps^e or the limit can fix it, and
// eps^e is a controller key; with eps^e pinned by eps^e' (eps^e must stay
// below it, and both are clamped by the dwell rule) the plan still keeps
// its changes to the controller and q*.
TEST(ConditionFixes, AStartOnALimitIsFixedOnlyThroughTheController) {
  const Scenario sc = load_scenario_arg("paper_3r", {{"joints.2.q0", "2.06"}}, LoadFor::Check);
  const FixPlan plan = plan_fix(condition_inputs(sc));
  ASSERT_TRUE(plan.fixed);
  ASSERT_EQ(plan.changes.size(), 1u);
  EXPECT_EQ(plan.changes.front().key, "controller.eps_e");
  EXPECT_LT(plan.changes.front().to, 0.0344);
  EXPECT_DOUBLE_EQ(plan.result.initial.q[1], 2.06);  // q0 untouched
}

}  // namespace
}  // namespace mm

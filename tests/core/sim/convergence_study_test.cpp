// The convergence study: from random initial conditions (q in F with a
// margin, any heading, targets within 4 m) every run reaches its target
// within 60 s of simulated time, and no run breaks (10), (11), the EE hold
// in m/p, the mode sequences, the bounds or the continuity of the controls.
#include <gtest/gtest.h>

#include <iostream>

#include "core/io/scenario_loader.hpp"
#include "support/guarantee_checker.hpp"
#include "support/sampling.hpp"
#include "support/sanitizer.hpp"

namespace mm {
namespace {

struct StudyResult {
  int converged = 0;
  int rho_violations = 0;       // runs in which (10) failed
  long transitions = 0;         // t intervals over all runs
  double time_to_target = 0.0;  // summed over converged runs [s]
  int with_violations = 0;
  double worst_jpinv = 0.0;
  double worst_d = 1e300;
  double slowest = 0.0;
  double worst_jump_rate = 0.0;  // max |u(k+1) - u(k)| / dt
  std::string first_failure;
};

StudyResult run_study(const Scenario& base, int samples, std::uint64_t seed) {
  StudyResult res;
  for (int i = 0; i < samples; ++i) {
    const Scenario sc = testing::draw_sample(base, seed, i);
    Simulation sim(sc);
    testing::GuaranteeChecker check(sc);
    check.observe(sim);
    bool done = false;
    const long max_steps = std::lround(60.0 / sc.sim.dt);
    for (long k = 0; k < max_steps && !done; ++k) {
      sim.step();
      check.observe(sim);
      // A set-point run is finished once it is within tolerance in e.
      done = sim.mode().mode == Mode::E && sim.tracking_error() <= sc.sim.tolerance;
    }
    for (char m : check.sequence) res.transitions += m == 't';
    if (done) {
      ++res.converged;
      res.time_to_target += sim.time();
      res.slowest = std::max(res.slowest, sim.time());
    } else if (res.first_failure.empty()) {
      res.first_failure =
          "sample " + std::to_string(i) + " did not converge (error " + std::to_string(sim.tracking_error()) + " m)";
    }
    if (check.max_jpinv_guarded > sc.controller.rho) ++res.rho_violations;
    if (!check.violations().empty()) {
      ++res.with_violations;
      if (res.first_failure.empty()) res.first_failure = "sample " + std::to_string(i) + ": " + check.report();
    }
    res.worst_jpinv = std::max(res.worst_jpinv, check.max_jpinv_guarded);
    res.worst_d = std::min(res.worst_d, check.min_d_feas);
    res.worst_jump_rate = std::max(res.worst_jump_rate, check.max_jump / sc.sim.dt);
  }
  return res;
}

void expect_all_good(const StudyResult& r, int samples) {
  EXPECT_EQ(r.converged, samples) << r.first_failure;
  EXPECT_EQ(r.with_violations, 0) << r.first_failure;
  ::testing::Test::RecordProperty("slowest_s", std::to_string(r.slowest));
  ::testing::Test::RecordProperty("worst_jpinv", std::to_string(r.worst_jpinv));
  std::cout << "  converged " << r.converged << "/" << samples << ", slowest " << r.slowest << " s, max ||J^+|| in e "
            << r.worst_jpinv << ", min d(q, F^c) " << r.worst_d << ", max control rate " << r.worst_jump_rate
            << " /s\n";
}

TEST(ConvergenceStudy, PaperRobot500Samples) {
  const Scenario base = load_scenario_arg("paper_3r");
  const int n = testing::study_samples(500);
  const StudyResult r = run_study(base, n, 1);
  expect_all_good(r, n);
}

TEST(ConvergenceStudy, PrismaticOffsetRobot500Samples) {
  const Scenario base = load_scenario_arg("prismatic_4");
  ASSERT_NE(base.robot.joint_offset, 0.0);
  const int n = testing::study_samples(500);
  const StudyResult r = run_study(base, n, 2);
  expect_all_good(r, n);
}

// F a general polytope A q <= b (linear_limits): q0 uniform in F with the
// margin (by rejection), and (11) holds against the exact distance to the
// nearest face in every run.
TEST(ConvergenceStudy, PolytopeLimits150Samples) {
  const Scenario base = load_scenario_arg("linear_limits");
  ASSERT_GT(base.robot.num_constraints(), 0);
  const int n = testing::study_samples(150);
  const StudyResult r = run_study(base, n, 5);
  expect_all_good(r, n);
  EXPECT_GE(r.worst_d, base.controller.eps_e);
}

// At high speed bounds, switching at rho' alone used to let ||J^+|| pass
// rho in the first half of e -> t. The e-law guard (docs/controller.md,
// "The e-law guard") keeps (10) by construction, with the predicted switch
// and without it.
TEST(EGuard, KeepsTenAtHighSpeedBoundsWithAndWithoutPrediction) {
  Scenario base = load_scenario_arg("paper_3r");
  base.controller.u_q_max.setConstant(8.0);
  base.controller.v_e_max = 2.0;
  const int n = testing::study_samples(200);
  const StudyResult on = run_study(base, n, 4);
  base.controller.predictive_switch = false;
  const StudyResult off = run_study(base, n, 4);
  std::cout << "  max ||J^+|| in e and the first half of e -> t: " << off.worst_jpinv << " without prediction, "
            << on.worst_jpinv << " with it (rho = " << base.controller.rho << ")\n";
  EXPECT_EQ(on.rho_violations, 0) << on.first_failure;
  EXPECT_EQ(on.with_violations, 0) << on.first_failure;
  EXPECT_EQ(off.rho_violations, 0) << off.first_failure;
  EXPECT_EQ(off.with_violations, 0) << off.first_failure;
  // Past rho', the e law runs on unchecked by (12): there only the guard
  // stands between ||J^+|| and rho.
  EXPECT_GT(off.worst_jpinv, base.controller.rho_switch + 0.1)
      << "the runs no longer pass rho': the guard is not exercised";
}

// platform_assist moves the platform in e as well, so that the arm stays
// nearer q* and fewer e -> t -> m switches are needed (docs/controller.md).
TEST(PlatformAssist, NeedsFewerSwitchesAndLessTime) {
  for (const char* name : {"paper_3r", "prismatic_4"}) {
    Scenario base = load_scenario_arg(name);
    const int n = testing::study_samples(200);
    const StudyResult off = run_study(base, n, 3);
    base.controller.platform_assist = true;
    const StudyResult on = run_study(base, n, 3);
    EXPECT_EQ(on.converged, n) << on.first_failure;
    EXPECT_EQ(on.with_violations, 0) << on.first_failure;
    const double sw_off = off.transitions / static_cast<double>(n), sw_on = on.transitions / static_cast<double>(n);
    const double t_off = off.time_to_target / off.converged, t_on = on.time_to_target / on.converged;
    std::cout << "  " << name << ": transitions per run " << sw_off << " -> " << sw_on << ", mean time to target "
              << t_off << " s -> " << t_on << " s\n";
    EXPECT_LT(sw_on, 0.8 * sw_off);
    EXPECT_LT(t_on, t_off);
  }
}

}  // namespace
}  // namespace mm

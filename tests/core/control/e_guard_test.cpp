// The e-law guard (src/core/control/e_guard.hpp, docs/controller.md "The
// e-law guard"): where its barriers sit, and the factor it returns for a
// command that approaches a limit plane or a singularity.
#include "core/control/e_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

TEST(EGuard, BarriersSitATenthOfTheWayToTheSwitchingThresholds) {
  const Scenario sc = load_scenario_arg("paper_3r");
  const ControllerParams& p = sc.controller;
  EXPECT_DOUBLE_EQ(guard_sigma_sq_bound(p), 1.0 / 25 + 0.1 * (1.0 / 16 - 1.0 / 25));
  EXPECT_DOUBLE_EQ(guard_distance_bound(p), 0.05 + 0.1 * (0.15 - 0.05));
}

// A joint heading for its limit: the factor lets its distance above the
// barrier fall at most at the rate margin / T.
TEST(EGuard, LimitPlaneFactorIsMarginOverHorizonAndRate) {
  const Scenario sc = load_scenario_arg("paper_3r");
  State s = sc.initial;
  Kinematics k;
  compute_kinematics(sc.robot, s, k);
  VecQ u = VecQ::Zero(3);
  u[1] = 100.0;  // q2 = 1.5 toward its max 2.0944
  const double T = 0.026;
  const double margin = sc.robot.joints[1].max - s.q[1] - guard_distance_bound(sc.controller);
  const double scale = e_guard_scale(sc.robot, sc.controller, s, k, u, T);
  // sigma_min^2 may limit it further, never less.
  const double eta = kGuardSoftening * (sc.controller.eps_e_switch - sc.controller.eps_e);
  EXPECT_LE(scale, (margin + eta) / (T * 100.0 + eta) + 1e-12);
  EXPECT_GT(scale, 0.5 * margin / (T * 100.0));
  u[1] = -100.0;  // away from the max, toward the min (3.59 away)
  const double away = e_guard_scale(sc.robot, sc.controller, s, k, u, T);
  EXPECT_GT(away, scale);
  u.setZero();
  EXPECT_DOUBLE_EQ(e_guard_scale(sc.robot, sc.controller, s, k, u, T), 1.0);
}

// Between 1/rho^2 and the barrier, a command that lowers sigma_min^2 is
// all but stopped (only the softening eta lets it creep); one that raises
// it is not slowed.
TEST(EGuard, StopsACommandTowardTheSingularityInsideTheBarrier) {
  const Scenario sc = load_scenario_arg("paper_3r");
  const ControllerParams& p = sc.controller;
  const double lo = 1.0 / (p.rho * p.rho), barrier = guard_sigma_sq_bound(p);
  // Straightening q2 = q3 toward 0 lowers sigma_min (0 when stretched out):
  // bisect for sigma^2 in (lo, barrier).
  State s = sc.initial;
  Kinematics k;
  double a = 0.0, b = 0.5;
  const double want = 0.5 * (lo + barrier);
  for (int i = 0; i < 60; ++i) {
    s.q[1] = s.q[2] = 0.5 * (a + b);
    compute_kinematics(sc.robot, s, k);
    (k.sigma_min_sq > want ? b : a) = s.q[2];
  }
  s.q[1] = s.q[2] = 0.5 * (a + b);
  compute_kinematics(sc.robot, s, k);
  ASSERT_GT(k.sigma_min_sq, lo);
  ASSERT_LT(k.sigma_min_sq, barrier);
  VecQ u = VecQ::Zero(3);
  u[1] = u[2] = -1.0;  // straighter: lower sigma_min^2
  EXPECT_LT(e_guard_scale(sc.robot, p, s, k, u, 0.026), 0.1);
  u[1] = u[2] = 1.0;
  EXPECT_EQ(e_guard_scale(sc.robot, p, s, k, u, 0.026), 1.0);
}

// The factor is continuous in the margin and the rate, also below the
// barrier where the rate changes sign. Under a steady pull the quantity
// decays toward the barrier and creeps below it at eta / T at most.
TEST(EGuard, BarrierFactorIsContinuousAndKeepsAboveMinusEta) {
  const double T = 0.03, eta = 1e-3;
  for (double margin : {-0.5e-3, 0.0, 1e-3, 0.05}) {
    const double below = barrier_factor(margin, -1e-9, T, eta), above = barrier_factor(margin, 1e-9, T, eta);
    EXPECT_NEAR(below, above, 1e-6) << margin;
  }
  EXPECT_DOUBLE_EQ(barrier_factor(0.05, 2.0, T, eta), 1.0);
  // Integrate dh/dt = f rate with a steady pull rate = -10 for 4 T.
  double h = 0.05;
  const double dt = 1e-6;
  for (int k = 0; k < static_cast<int>(4 * T / dt); ++k) h += dt * barrier_factor(h, -10.0, T, eta) * -10.0;
  EXPECT_GT(h, -4.0 * eta);
  EXPECT_LT(h, 0.05 * std::exp(-2.0)) << "the pull is not slowed to nothing";
}

// The bound on the drop of sigma_min^2 over a joint step covers the drop
// itself, for revolute and prismatic chains and steps from tiny to large
// (sigma_sq_drop_bound: the guard skips its point ahead with it).
TEST(EGuard, DropBoundCoversTheFallOfSigmaMinSquared) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const char* name : {"paper_3r", "prismatic_4", "pr_arm", "linear_limits"}) {
    const Scenario sc = load_scenario_arg(name);
    for (int trial = 0; trial < 2000; ++trial) {
      State s = sc.initial;
      for (int i = 0; i < sc.robot.n; ++i) s.q[i] += unit(rng);
      State to = s;
      const double size = std::pow(10.0, -6.0 + 6.0 * (0.5 + 0.5 * unit(rng)));  // 1e-6 .. 1
      for (int i = 0; i < sc.robot.n; ++i) to.q[i] += size * unit(rng);
      Kinematics k, kt;
      compute_kinematics(sc.robot, s, k);
      compute_kinematics(sc.robot, to, kt);
      EXPECT_LE(k.sigma_min_sq - kt.sigma_min_sq, sigma_sq_drop_bound(sc.robot, s.q, to.q, k.sigma_min_sq))
          << name << " trial " << trial;
    }
  }
}

// Without limit planes the guard's factor is the sigma_min^2 barrier's on
// the secant alone, exactly, also where it skips the point ahead because
// the bound leaves the factor at 1.
TEST(EGuard, FactorIsTheSecantsWhetherOrNotThePointAheadIsSkipped) {
  Scenario sc = load_scenario_arg("paper_3r");
  for (int i = 0; i < sc.robot.n; ++i) {
    sc.robot.joints[i].min = -std::numeric_limits<double>::infinity();
    sc.robot.joints[i].max = std::numeric_limits<double>::infinity();
  }
  const GuardBounds g = guard_bounds(sc.controller);
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int skipped = 0, slowed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    State s = sc.initial;
    for (int i = 0; i < sc.robot.n; ++i) s.q[i] += 1.5 * unit(rng);
    Kinematics k;
    compute_kinematics(sc.robot, s, k);
    VecQ u(sc.robot.n);
    const double speed = std::pow(10.0, -5.0 + 6.0 * (0.5 + 0.5 * unit(rng)));  // 1e-5 .. 10 rad/s
    for (int i = 0; i < sc.robot.n; ++i) u[i] = speed * unit(rng);
    const double T = 0.026;
    const double h = 1e-2 * T;
    State ahead = s;
    for (int i = 0; i < sc.robot.n; ++i) ahead.q[i] = s.q[i] + h * u[i];
    const double lambda = min_eigenvalue_sym2(k.JJt);
    const double rate = (sigma_min_sq_near(sc.robot, s, k, ahead) - lambda) / h;
    const double want = std::min(1.0, barrier_factor(lambda - g.sigma_sq, rate, T, g.eta_s));
    EXPECT_EQ(e_guard_scale(sc.robot, g, s, k, u, T), want) << trial;
    const double margin = lambda - g.sigma_sq;
    if (margin > 0.0 && 100.2 * (sigma_sq_drop_bound(sc.robot, s.q, ahead.q, lambda) + 1e-9 * k.JJt.trace()) <= margin)
      ++skipped;
    if (want < 1.0) ++slowed;
  }
  // Both branches are exercised.
  EXPECT_GT(skipped, 100);
  EXPECT_GT(slowed, 100);
}

}  // namespace
}  // namespace mm

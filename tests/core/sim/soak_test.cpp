// Soak: the paper's 3R robot chases a target that never stops moving, for
// 10^7 steps (10^4 s of simulated time at dt = 1 ms). Every step is checked
// by the independent guarantee checker ((10), (11), the EE hold in m and p,
// the mode sequences, the bounds and continuity) and for finite numbers;
// nothing is stored per step. The resident set size is read at checkpoints
// and must not grow after the warm-up.
//
// The target glides at kGlideSpeed towards a goal drawn by a seeded generator
// in a disc around the platform; once the EE has converged on it (in e,
// within sim.tolerance), the next goal is drawn. Every goal must be reached
// within kReachTime of the target's arrival: the convergence study finds
// every run from a random start converging within 60 s. The target is moved
// in small steps (set_target every kMoveEvery steps) rather than jumped, so
// that the e command stays continuous and the continuity check applies
// throughout.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "support/guarantee_checker.hpp"
#include "support/sanitizer.hpp"

namespace mm {
namespace {

// 10 million steps; 2 million under a sanitizer (support/sanitizer.hpp).
constexpr long kSteps = testing::under_sanitizer() ? 2'000'000 : 10'000'000;
constexpr long kCheckpointEvery = 1'000'000;  // steps between RSS readings
constexpr long kWarmupCheckpoints = 1;        // readings before the baseline
// Allowed RSS growth after the warm-up [bytes]. A step allocates nothing
// (no_allocation_test), so any steady growth is a leak; the bound leaves
// room for a few pages touched late (code run for the first time, the
// allocator's bookkeeping).
constexpr long kMaxGrowthBytes = 256 * 1024;
constexpr double kReachTime = 60.0;   // [s] after the target arrives
constexpr double kGlideSpeed = 0.25;  // [m/s] of the target, below v_e_max
constexpr double kGoalRadius = 2.5;   // [m] around the platform
constexpr long kMoveEvery = 10;       // steps between target updates

struct Memory {
  long resident = -1;   // RSS [bytes]
  long anonymous = -1;  // RSS not backed by files (heap, stack) [bytes]
};

Memory memory_now() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = -1, pages_file = 0;
  statm >> pages_total >> pages_resident >> pages_file;
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages_resident < 0) return {};
  return {pages_resident * page, (pages_resident - pages_file) * page};
}

TEST(Soak, TenMillionStepsWithAMovingTargetKeepEveryGuaranteeAndFlatMemory) {
  const Scenario sc = load_scenario_arg("paper_3r");
  const double dt = sc.sim.dt;
  const long reach_steps = std::lround(kReachTime / dt);
  Simulation sim(sc);
  testing::GuaranteeChecker check(sc);
  std::mt19937_64 rng(20260101);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  Vec2 target = sc.path.target, goal = target;
  long goals = 0, missed = 0;
  long arrived_at = -1;       // step at which the target reached the goal
  double longest_wait = 0.0;  // [s] from arrival to convergence
  const auto new_goal = [&] {
    ++goals;
    arrived_at = -1;
    const double r = kGoalRadius * std::sqrt(unit(rng));
    const double a = 2 * std::numbers::pi * unit(rng);
    goal = Vec2(sim.state().x, sim.state().y) + r * Vec2(std::cos(a), std::sin(a));
  };
  std::vector<Memory> rss;
  rss.reserve(kSteps / kCheckpointEvery + 1);
  long first_violation_step = -1;

  check.observe(sim);
  new_goal();
  for (long k = 1; k <= kSteps; ++k) {
    if ((k - 1) % kMoveEvery == 0 && target != goal) {
      const Vec2 to_goal = goal - target;
      const double hop = kGlideSpeed * dt * kMoveEvery;
      target = to_goal.norm() <= hop ? goal : Vec2(target + hop * to_goal.normalized());
      sim.set_target(target);
      if (target == goal) arrived_at = k;
    }
    sim.step();
    check.observe(sim);
    if (!sim.finite()) FAIL() << "non-finite state at step " << k;
    if (arrived_at >= 0) {
      const bool converged = sim.mode().mode == Mode::E && sim.tracking_error() <= sc.sim.tolerance;
      if (converged) longest_wait = std::max(longest_wait, (k - arrived_at) * dt);
      if (converged || k - arrived_at >= reach_steps) {
        missed += converged ? 0 : 1;
        new_goal();
      }
    }
    if (first_violation_step < 0 && !check.violations().empty()) first_violation_step = k;
    if (k % kCheckpointEvery == 0) {
      // The checker keeps the mode of every interval; drop them so that its
      // own bookkeeping does not count as growth.
      check.sequence.clear();
      rss.push_back(memory_now());
    }
  }

  EXPECT_TRUE(check.violations().empty()) << "first at step " << first_violation_step << ": " << check.report();
  EXPECT_GE(check.min_d_feas, sc.controller.eps_e);
  EXPECT_LE(check.max_jpinv_guarded, sc.controller.rho);

  ASSERT_EQ(rss.size(), static_cast<size_t>(kSteps / kCheckpointEvery));
  ASSERT_GT(rss.front().resident, 0) << "cannot read /proc/self/statm";
  const Memory baseline = rss[kWarmupCheckpoints - 1];
  Memory peak = baseline;
  for (size_t i = kWarmupCheckpoints; i < rss.size(); ++i) {
    peak.resident = std::max(peak.resident, rss[i].resident);
    peak.anonymous = std::max(peak.anonymous, rss[i].anonymous);
  }
  std::printf(
      "soak: RSS %ld KiB after the warm-up, %ld KiB at most later (%+ld KiB; "
      "not file-backed: %+ld KiB); "
      "%ld goals, %ld missed, at most %.1f s from arrival to convergence; "
      "min d(q, F^c) %.4f, max ||J^+|| in e %.4f\n",
      baseline.resident / 1024, peak.resident / 1024, (peak.resident - baseline.resident) / 1024,
      (peak.anonymous - baseline.anonymous) / 1024, goals, missed, longest_wait, check.min_d_feas,
      check.max_jpinv_guarded);
  EXPECT_LE(peak.resident - baseline.resident, kMaxGrowthBytes);
  EXPECT_LE(peak.anonymous - baseline.anonymous, kMaxGrowthBytes);
  // The chase is real: every goal was reached, and there were many.
  EXPECT_EQ(missed, 0);
  EXPECT_GE(goals, 100);
}

}  // namespace
}  // namespace mm

// A property test over parameters, not only over initial conditions: draw
// parameter sets near the edge of what the loader accepts (dtau^t up to
// 0.4 s, eps^e' barely above eps^e, rho' up to 0.999 rho, joint ranges that
// hug q*, fast joints) on a 3R arm, the PR arm, the RPRR robot and an
// 8-joint R/P mix. Every set the loader accepts must keep every guarantee
// over a whole run under the independent checker (tests/support); every set
// it refuses must be refused with an InputError that names a key and a rule
// (exit 2 in the front ends). At least 300 accepted sets (fewer under the
// sanitizers, where a step costs about ten times as much).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/robot_monitor.hpp"
#include "support/edge_draw.hpp"
#include "support/guarantee_checker.hpp"
#include "support/sanitizer.hpp"

namespace mm {
namespace {

using testing::base_of;
using testing::draw_edge;
using testing::load_with;
using testing::num;

struct Tally {
  int accepted = 0, refused = 0, broken = 0, converged = 0, max_cycles = 0;
  double shortest_e = 1e300;  // the shortest e interval after m of any accepted set [s]
  std::string first_failure;
};

void run_family(const std::string& name, int want_accepted, std::uint64_t seed, Tally& all) {
  const Scenario base = base_of(name);
  std::mt19937_64 rng(seed);
  Tally t;
  // Long enough to converge: every drawn target lies within 2.9 m of the
  // origin, and a far one is reached in e-m cycles (docs/controller.md,
  // "Inchworm").
  const double duration = testing::under_sanitizer() ? 20.0 : 120.0;
  for (int attempt = 0; attempt < 40 * want_accepted && t.accepted < want_accepted; ++attempt) {
    std::vector<Override> sets = draw_edge(base, rng);
    sets.push_back({"sim.duration", num(duration)});
    Scenario sc;
    try {
      sc = load_with(name, sets);
    } catch (const InputError& e) {
      ++t.refused;
      const std::string what = e.what();
      EXPECT_FALSE(e.key().empty()) << what;
      EXPECT_NE(what.find("key '"), std::string::npos) << what;
      continue;
    }
    ++t.accepted;
    Simulation sim(sc);
    testing::GuaranteeChecker check(sc);
    RobotMonitor monitor;
    check.observe(sim);
    monitor.observe(sim);
    const long steps = std::lround(sc.sim.duration / sc.sim.dt);
    for (long k = 0; k < steps; ++k) {
      sim.step();
      check.observe(sim);
      monitor.observe(sim);
      ASSERT_TRUE(sim.finite()) << name << " attempt " << attempt;
    }
    const RobotSummary& sum = monitor.summary();
    t.max_cycles = std::max(t.max_cycles, sum.cycles);
    t.shortest_e = std::min(t.shortest_e, check.shortest_e_after_m);
    t.converged += sum.converged;
    // Every guarantee, the dwell bound among them (the monitor's viol_dwell
    // and the checker's own premise of it), and convergence.
    if (!check.violations().empty() || !sum.guarantees_kept() || (!sum.converged && !testing::under_sanitizer())) {
      ++t.broken;
      if (t.first_failure.empty()) {
        std::ostringstream o;
        o << name << " attempt " << attempt << ":";
        for (const Override& ov : sets) o << " --set " << ov.key << "=" << ov.value;
        o << "\n" << check.report() << (sum.converged ? "" : "\n  not converged");
        for (int g = 0; g < static_cast<int>(Guarantee::Count); ++g) {
          if (sum.broken[g].steps > 0) o << "\n  monitor: " << guarantee_name(static_cast<Guarantee>(g));
        }
        t.first_failure = o.str();
      }
    }
  }
  std::cout << "  " << name << ": " << t.accepted << " accepted, " << t.refused << " refused, " << t.broken
            << " broke a guarantee or did not converge, " << t.converged << " converged; e-m cycles: max "
            << t.max_cycles << "; shortest e after m " << t.shortest_e << " s\n";
  EXPECT_EQ(t.accepted, want_accepted) << name << ": too few accepted sets to test";
  EXPECT_EQ(t.broken, 0) << t.first_failure;
  all.accepted += t.accepted;
}

TEST(ParameterEdge, EveryAcceptedSetKeepsEveryGuarantee) {
  const int per_robot = testing::under_sanitizer() ? 20 : 80;
  Tally all;
  run_family("paper_3r", per_robot, 11, all);
  run_family("pr_arm", per_robot, 12, all);
  run_family("prismatic_4", per_robot, 13, all);
  run_family("mix8", per_robot, 14, all);
  if (!testing::under_sanitizer()) {
    EXPECT_GE(all.accepted, 300);
  }
}

}  // namespace
}  // namespace mm

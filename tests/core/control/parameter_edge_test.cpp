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
#include "core/sim/interval_budget.hpp"
#include "core/sim/robot_monitor.hpp"
#include "support/guarantee_checker.hpp"
#include "support/sanitizer.hpp"

namespace mm {
namespace {

// Eight joints, revolute and prismatic mixed; limits and q* set per draw.
constexpr const char* kEightJoints = R"(name = "8-joint R/P mix"
[platform]
x = 0.0
y = 0.0
theta = 0.0
joint_offset = 0.1
[[joints]]
type = "revolute"
length = 0.3
q0 = 0.3
q_star = 0.3
[[joints]]
type = "revolute"
length = 0.3
min = -1.5
max = 1.5
q0 = 0.6
q_star = 0.6
[[joints]]
type = "prismatic"
length = 0.2
min = -0.2
max = 0.6
q0 = 0.2
q_star = 0.2
[[joints]]
type = "revolute"
length = 0.25
min = -1.5
max = 1.5
q0 = 0.5
q_star = 0.5
[[joints]]
type = "revolute"
length = 0.25
min = -1.5
max = 1.5
q0 = -0.4
q_star = -0.4
[[joints]]
type = "prismatic"
length = 0.15
min = -0.25
max = 0.55
q0 = 0.15
q_star = 0.15
[[joints]]
type = "revolute"
length = 0.2
min = -1.5
max = 1.5
q0 = 0.4
q_star = 0.4
[[joints]]
type = "revolute"
length = 0.2
min = -1.5
max = 1.5
q0 = 0.3
q_star = 0.3
[target]
x = 1.0
y = 1.0
)";

Scenario base_of(const std::string& name) {
  if (name == "mix8") return load_scenario_text(kEightJoints, "<mix8>");
  return load_scenario_arg(name);
}

Scenario load_with(const std::string& name, const std::vector<Override>& sets) {
  if (name == "mix8") return load_scenario_text(kEightJoints, "<mix8>", sets);
  return load_scenario_arg(name, sets);
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// One parameter set near the edges, as --set overrides on `base`.
std::vector<Override> draw_edge(const Scenario& base, std::mt19937_64& rng) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto log_uni = [&](double lo, double hi) { return std::exp(uni(std::log(lo), std::log(hi))); };
  std::vector<Override> s;
  const double dt = base.sim.dt;
  const double rho = uni(3.0, 8.0);
  s.push_back({"controller.rho", num(rho)});
  s.push_back({"controller.rho_switch", num(rho * uni(0.5, 0.999))});
  const double eps_e = uni(0.02, 0.1);
  s.push_back({"controller.eps_e", num(eps_e)});
  s.push_back({"controller.eps_e_switch", num(eps_e + log_uni(1e-3, 0.2))});
  s.push_back({"controller.dtau_t", num(std::max(dt, log_uni(dt, 0.4)))});
  s.push_back({"controller.delta_m_switch", num(uni(0.01, 0.2))});
  s.push_back({"controller.u_q_max", num(log_uni(0.5, 10.0))});
  s.push_back({"controller.v_e_max", num(uni(0.3, 2.5))});
  s.push_back({"controller.predictive_switch", uni(0, 1) < 0.5 ? "true" : "false"});
  // Ranges that hug q*: each limited joint gets [q* - a, q* + b].
  for (int i = 0; i < base.robot.n; ++i) {
    const Joint& j = base.robot.joints[i];
    if (!j.has_min() && !j.has_max()) continue;
    const double qs = base.controller.q_star[i];
    const double a = log_uni(0.12, 1.2), b = log_uni(0.12, 1.2);
    double lo = qs - a, hi = qs + b;
    if (j.type == JointType::Prismatic) lo = std::max(lo, -j.length);  // no negative link
    const std::string k = "joints." + std::to_string(i) + ".";
    s.push_back({k + "min", num(lo)});
    s.push_back({k + "max", num(hi)});
    // q0 inside, away from the limits by a little more than eps^e.
    const double m = std::min(0.5 * (hi - lo), eps_e + 0.02);
    s.push_back({k + "q0", num(uni(lo + m, hi - m))});
  }
  s.push_back({"platform.theta", num(uni(-3.14, 3.14))});
  s.push_back({"target.x", num(uni(-2.0, 2.0))});
  s.push_back({"target.y", num(uni(-2.0, 2.0))});
  return s;
}

struct Tally {
  int accepted = 0, refused = 0, chatter = 0, broken = 0, converged = 0, over_budget = 0, max_intervals = 0;
  std::string first_failure;
};

void run_family(const std::string& name, int want_accepted, std::uint64_t seed, Tally& all) {
  const Scenario base = base_of(name);
  std::mt19937_64 rng(seed);
  Tally t;
  // The loader's dry run (the chattering rule) covers the same 60 s as the run.
  const double duration = testing::under_sanitizer() ? 20.0 : 60.0;
  for (int attempt = 0; attempt < 40 * want_accepted && t.accepted < want_accepted; ++attempt) {
    std::vector<Override> sets = draw_edge(base, rng);
    sets.push_back({"sim.duration", num(duration)});
    Scenario sc;
    try {
      sc = load_with(name, sets);
    } catch (const InputError& e) {
      ++t.refused;
      const std::string what = e.what();
      if (what.find("the run chatters: ") != std::string::npos) {
        // Not one key's rule: the message names the source and every --set.
        ++t.chatter;
        EXPECT_NE(what.find("(with --set "), std::string::npos) << what;
        continue;
      }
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
    // e, m and p intervals, counted by the monitor (not by the loader's
    // counter); the t between every two of them is not counted again.
    int intervals = 0;
    for (Mode m : {Mode::E, Mode::M, Mode::P}) intervals += sum.intervals[static_cast<int>(m)];
    if (intervals > t.max_intervals && std::getenv("MMSIM_SHOW_CHATTER") != nullptr) {
      std::cout << "  " << name << " " << intervals << " intervals:";
      for (const Override& ov : sets) std::cout << " --set " << ov.key << "=" << ov.value;
      std::cout << "\n";
    }
    t.max_intervals = std::max(t.max_intervals, intervals);
    t.over_budget += intervals > kMaxModeIntervals;
    t.converged += sum.converged;
    if (!check.violations().empty() || !sum.guarantees_kept()) {
      ++t.broken;
      if (t.first_failure.empty()) {
        std::ostringstream o;
        o << name << " attempt " << attempt << ":";
        for (const Override& ov : sets) o << " --set " << ov.key << "=" << ov.value;
        o << "\n" << check.report();
        for (int g = 0; g < static_cast<int>(Guarantee::Count); ++g) {
          if (sum.broken[g].steps > 0) o << "\n  monitor: " << guarantee_name(static_cast<Guarantee>(g));
        }
        t.first_failure = o.str();
      }
    }
  }
  std::cout << "  " << name << ": " << t.accepted << " accepted, " << t.refused << " refused (" << t.chatter
            << " as chattering), " << t.broken << " broke a guarantee, " << t.converged
            << " converged; e/m/p intervals: max " << t.max_intervals << ", " << t.over_budget << " runs over "
            << kMaxModeIntervals << "\n";
  EXPECT_EQ(t.accepted, want_accepted) << name << ": too few accepted sets to test";
  EXPECT_EQ(t.broken, 0) << t.first_failure;
  EXPECT_EQ(t.over_budget, 0) << name << ": an accepted set chattered";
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

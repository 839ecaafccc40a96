// The paper's other robots, each run whole under the guarantee checker:
// the PR arm of Fig. 4 (a switch out of e on ||J^+||, with (10) kept), the
// dual-arm platform of Fig. 2 (the midpoint of the hands converges, arms
// within +-pi/2) and the 4R arm with polytope limits (switches on
// d(q, F^c) as well as on ||J^+||).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "support/guarantee_checker.hpp"

namespace mm {
namespace {

// The state at each e -> t switch, as the run saw it at that step.
struct SwitchOutOfE {
  double t;
  double jpinv;
  double d_feas;
};

struct CheckedRun {
  bool converged = false;  // ends in e within tolerance
  std::vector<SwitchOutOfE> switches;
  double max_hand_offset = 0;   // max | p_e - (hand_a + hand_b) / 2 | [m] (dual arm)
  double min_arm_margin = 1e9;  // min over arm joints of pi/2 - |q_i| [rad] (dual arm)
};

// Hand (tip) of joint `tip` from the state alone: the angles summed along
// the path to the root, each link added with cos and sin.
Vec2 hand(const Robot& r, const State& s, int tip) {
  std::vector<int> path;
  for (int j = tip; j >= 0; j = r.parent[j]) path.insert(path.begin(), j);
  Vec2 p(s.x - r.joint_offset * std::sin(s.theta), s.y + r.joint_offset * std::cos(s.theta));
  double angle = s.theta;
  for (int j : path) {
    if (r.joints[j].type == JointType::Revolute) angle += s.q[j];
    const double ext = r.joints[j].length + (r.joints[j].type == JointType::Prismatic ? s.q[j] : 0.0);
    p += ext * Vec2(std::cos(angle), std::sin(angle));
  }
  return p;
}

CheckedRun run_checked(const Scenario& sc, testing::GuaranteeChecker& check) {
  Simulation sim(sc);
  CheckedRun run;
  const bool dual = sc.robot.ee_tips == ((1u << 2) | (1u << 4));
  auto observe = [&] {
    check.observe(sim);
    if (!dual) return;
    const Vec2 mid = 0.5 * (hand(sc.robot, sim.state(), 2) + hand(sc.robot, sim.state(), 4));
    run.max_hand_offset = std::max(run.max_hand_offset, (sim.kinematics().p_e - mid).norm());
    for (int i = 1; i < 5; ++i) {
      run.min_arm_margin = std::min(run.min_arm_margin, std::numbers::pi / 2 - std::abs(sim.state().q[i]));
    }
  };
  observe();
  Mode last = sim.mode().mode;
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    observe();
    const Mode now = sim.mode().mode;
    if (last == Mode::E && now == Mode::T) {
      run.switches.push_back({sim.time(), sim.kinematics().jpinv(), sim.kinematics().d_feas});
    }
    last = now;
  }
  run.converged = sim.mode().mode == Mode::E && sim.tracking_error() <= sc.sim.tolerance;
  return run;
}

// Fig. 4: as q2 retracts toward the target near the platform, ||J^+|| =
// 1 / q2 grows; e is left on ||J^+|| near rho' while d(q, F^c) is still
// clear of eps^e', and (10) holds throughout.
TEST(PrArm, LeavesEOnJacobianNormAndKeepsTen) {
  const Scenario sc = load_scenario_arg("pr_arm");
  ASSERT_EQ(sc.robot.n, 2);
  ASSERT_EQ(sc.robot.joints[1].type, JointType::Prismatic);
  ASSERT_GT(sc.robot.joints[1].min, 0.0);
  testing::GuaranteeChecker check(sc);
  const CheckedRun run = run_checked(sc, check);
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_TRUE(run.converged);
  ASSERT_FALSE(run.switches.empty()) << "e was never left";
  const SwitchOutOfE& first = run.switches.front();
  // The switch fires at rho' or, from the predicted rate, a little before.
  EXPECT_GT(first.jpinv, 0.9 * sc.controller.rho_switch);
  EXPECT_GT(first.d_feas, sc.controller.eps_e_switch) << "the switch came from (11), not (10)";
  EXPECT_LE(check.max_jpinv_guarded, sc.controller.rho);
  EXPECT_GT(check.max_jpinv_guarded, 0.9 * sc.controller.rho_switch);
}

// Fig. 2: the midpoint of the hands is what converges; the arm joints stay
// within +-pi/2 by at least eps^e, the run turns the platform (p).
TEST(DualArm, MidpointOfHandsConvergesWithinLimits) {
  const Scenario sc = load_scenario_arg("dual_arm");
  ASSERT_EQ(sc.robot.n, 5);
  ASSERT_EQ(sc.robot.parent[3], 0) << "the right arm sits on the torso";
  for (int i = 1; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(sc.robot.joints[i].min, -std::numbers::pi / 2) << i;
    EXPECT_DOUBLE_EQ(sc.robot.joints[i].max, std::numbers::pi / 2) << i;
  }
  testing::GuaranteeChecker check(sc);
  const CheckedRun run = run_checked(sc, check);
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_TRUE(run.converged);
  EXPECT_LT(run.max_hand_offset, 1e-12);
  EXPECT_GE(run.min_arm_margin, sc.controller.eps_e);
  const std::string seq(check.sequence.begin(), check.sequence.end());
  EXPECT_NE(seq.find('p'), std::string::npos) << seq;
}

// The polytope A q <= b: e is left both on d(q, F^c) <= eps^e' and on
// ||J^+|| >= rho', and (11) holds against the exact polytope distance.
TEST(LinearLimits, LeavesEOnBothConditionsAndKeepsEleven) {
  const Scenario sc = load_scenario_arg("linear_limits");
  for (int i = 0; i < sc.robot.n; ++i) {
    EXPECT_FALSE(sc.robot.joints[i].has_min() || sc.robot.joints[i].has_max()) << "F is no box";
  }
  ASSERT_GE(sc.robot.num_constraints(), 7);
  testing::GuaranteeChecker check(sc);
  const CheckedRun run = run_checked(sc, check);
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_TRUE(run.converged);
  int on_d = 0, on_j = 0;
  for (const SwitchOutOfE& s : run.switches) {
    if (s.d_feas <= sc.controller.eps_e_switch + 0.01) ++on_d;
    if (s.jpinv >= 0.9 * sc.controller.rho_switch) ++on_j;
  }
  EXPECT_GT(on_d, 0);
  EXPECT_GT(on_j, 0);
  EXPECT_GE(check.min_d_feas, sc.controller.eps_e);
  EXPECT_LT(check.min_d_feas, sc.controller.eps_e_switch) << "the run never came near the polytope's faces";
}

}  // namespace
}  // namespace mm

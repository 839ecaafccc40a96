// The switching rules of section IV (src/core/control/switching.hpp), one
// at a time: (12) with its predictive clauses, the f = 0 exceptions.
#include "core/control/switching.hpp"

#include <gtest/gtest.h>

#include "core/model/kinematics.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

struct AtStart {
  Scenario sc = load_scenario_arg("paper_3r");
  Kinematics k;
  AtStart() { compute_kinematics(sc.robot, sc.initial, k); }
};

// sigma_min^2 falling at a rate that reaches 1/rho^2 just inside the
// horizon leaves e; just outside it does not; without prediction it never
// does (the state itself is clear of (12)).
TEST(Switching, PredictedSigmaCrossingLeavesE) {
  AtStart a;
  const ControllerParams& p = a.sc.controller;
  const double horizon = 0.05;
  ASSERT_GT(a.k.sigma_min_sq, 1.0 / (p.rho_switch * p.rho_switch));
  const double to_bound = a.k.sigma_min_sq - 1.0 / (p.rho * p.rho);
  SwitchRates r;
  r.valid = true;
  r.qdot = VecQ::Zero(a.sc.robot.n);
  r.sigma_min_sq = -1.01 * to_bound / horizon;
  EXPECT_TRUE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, r, horizon));
  r.sigma_min_sq = -0.99 * to_bound / horizon;
  EXPECT_FALSE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, r, horizon));
  r.sigma_min_sq = -1.01 * to_bound / horizon;
  ControllerParams off = p;
  off.predictive_switch = false;
  EXPECT_FALSE(should_leave_e(a.sc.robot, a.sc.initial, a.k, off, r, horizon));
  r.valid = false;
  EXPECT_FALSE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, r, horizon));
}

// A joint heading for its limit fast enough to reach eps^e within the
// horizon leaves e; slower does not.
TEST(Switching, PredictedLimitCrossingLeavesE) {
  AtStart a;
  const ControllerParams& p = a.sc.controller;
  const double horizon = 0.05;
  const double to_limit = a.sc.robot.joints[1].max - a.sc.initial.q[1] - p.eps_e;  // q2 toward its max
  SwitchRates r;
  r.valid = true;
  r.sigma_min_sq = 0.0;
  r.qdot = VecQ::Zero(a.sc.robot.n);
  r.qdot[1] = 1.01 * to_limit / horizon;
  EXPECT_TRUE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, r, horizon));
  r.qdot[1] = 0.99 * to_limit / horizon;
  EXPECT_FALSE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, r, horizon));
}

// (12) itself: past rho' or within eps^e' of a limit.
TEST(Switching, ThresholdsOfTwelve) {
  AtStart a;
  ControllerParams p = a.sc.controller;
  SwitchRates none;
  EXPECT_FALSE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, none, 0.05));
  p.rho_switch = 0.99 * a.k.jpinv();
  EXPECT_TRUE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, none, 0.05));
  p = a.sc.controller;
  p.eps_e_switch = a.k.d_feas + 1e-9;
  EXPECT_TRUE(should_leave_e(a.sc.robot, a.sc.initial, a.k, p, none, 0.05));
}

// Near f = 0 the m law does not hold the EE and p is never asked for.
TEST(Switching, NoPlatformModeNearFZero) {
  AtStart a;
  ControllerParams p = a.sc.controller;
  Kinematics k = a.k;
  k.align = 0.0;
  EXPECT_TRUE(platform_blocks_m(k, p, 0.0, 0.05));
  EXPECT_DOUBLE_EQ(ee_hold_weight(k, p), 1.0);
  k.f = Vec2(0.5 * p.eps_m, 0.0);
  EXPECT_FALSE(platform_blocks_m(k, p, 0.0, 0.05));
  EXPECT_DOUBLE_EQ(ee_hold_weight(k, p), 0.25);
  k.f = Vec2::Zero();
  EXPECT_DOUBLE_EQ(ee_hold_weight(k, p), 0.0);
}

}  // namespace
}  // namespace mm

// Each mode's law against the constraint it must satisfy, through (9):
// p_e' = u_v R e1 + u_w S p_em + J u_q.
#include "core/control/mode_laws.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/control/input_bounds.hpp"
#include "core/control/transition.hpp"
#include "core/io/scenario_loader.hpp"
#include "support/folded_arms.hpp"

namespace mm {
namespace {

Vec2 ee_velocity(const Kinematics& k, const Controls& u) {
  return u.u_v * k.heading + u.u_w * perp(k.p_em) + k.J * u.u_q;
}

class LawTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { sc = load_scenario_arg(GetParam()); }
  // A random state with q inside F.
  State random_state(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    State s = sc.initial;
    s.theta = std::numbers::pi * (2 * u(rng) - 1);
    for (int i = 0; i < sc.robot.n; ++i) {
      const Joint& j = sc.robot.joints[i];
      s.q[i] = j.has_min() ? j.min + 0.1 + (j.max - j.min - 0.2) * u(rng) : 6 * u(rng) - 3;
    }
    return s;
  }
  Scenario sc;
};

TEST_P(LawTest, ManipulatorModeHoldsTheEndEffectorExactly) {
  std::mt19937 rng(5);
  int scaled = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const State s = random_state(rng);
    Kinematics k;
    compute_kinematics(sc.robot, s, k);
    const Controls u = m_law({sc.robot, sc.controller, s, k});
    EXPECT_LT(ee_velocity(k, u).norm(), 1e-12) << "align " << k.align;
    scaled += std::abs(k.align) < sc.controller.eps_m_switch;
  }
  EXPECT_GT(scaled, 10) << "the sample must include states near align = 0";
}

TEST_P(LawTest, ManipulatorModeIsContinuousThroughAlignZero) {
  // align depends on q only (it is the body-frame x of p_em): sweep q1 round
  // the circle, find both zeros of align, and compare the controls just
  // either side of each. Dividing by align, as (18) does, would blow up there.
  State s = sc.initial;
  auto at = [&](double q1, Kinematics& k) {
    s.q[0] = q1;
    compute_kinematics(sc.robot, s, k);
    return m_law({sc.robot, sc.controller, s, k});
  };
  Kinematics k;
  int crossings = 0;
  const int n = 720;
  double prev_q1 = -std::numbers::pi;
  at(prev_q1, k);
  double prev_align = k.align;
  for (int i = 1; i <= n; ++i) {
    const double q1 = -std::numbers::pi + 2 * std::numbers::pi * i / n;
    at(q1, k);
    if ((k.align > 0) != (prev_align > 0)) {
      ++crossings;
      double lo = prev_q1, hi = q1;  // bisect to the zero of align
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        Kinematics km;
        at(mid, km);
        ((km.align > 0) == (prev_align > 0) ? lo : hi) = mid;
      }
      Kinematics ka, kb;
      const Controls a = at(lo - 1e-7, ka), b = at(hi + 1e-7, kb);
      EXPECT_NE(ka.align > 0, kb.align > 0);
      EXPECT_LT(std::abs(a.u_v - b.u_v), 1e-4);
      EXPECT_LT(std::abs(a.u_w - b.u_w), 1e-4);
      EXPECT_LT((a.u_q - b.u_q).cwiseAbs().maxCoeff(), 1e-4);
    }
    prev_q1 = q1;
    prev_align = k.align;
  }
  EXPECT_EQ(crossings, 2);
}

TEST_P(LawTest, PlatformModeTurnsAboutTheFirstJointAndHoldsTheArm) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const State s = random_state(rng);
    Kinematics k;
    compute_kinematics(sc.robot, s, k);
    const double dir = trial % 2 ? 1.0 : -1.0;
    const Controls u = p_law({sc.robot, sc.controller, s, k}, dir);
    EXPECT_LT(ee_velocity(k, u).norm(), 1e-12);
    EXPECT_NEAR(u.u_w + u.u_q[0], 0.0, 1e-15);                      // the arm keeps its world heading
    for (int i = 1; i < sc.robot.n; ++i) EXPECT_EQ(u.u_q[i], 0.0);  // (20)
    // p_j' = (u_v - d u_w) R e1 = 0
    EXPECT_NEAR(u.u_v - sc.robot.joint_offset * u.u_w, 0.0, 1e-15);
    EXPECT_GT(dir * u.u_w, 0.0);
  }
}

TEST_P(LawTest, EndEffectorModeMovesTheEndEffectorAlongItsCommand) {
  std::mt19937 rng(13);
  for (bool assist : {false, true}) {
    sc.controller.platform_assist = assist;
    for (int trial = 0; trial < 500; ++trial) {
      const State s = random_state(rng);
      Kinematics k;
      compute_kinematics(sc.robot, s, k);
      if (k.jpinv() > sc.controller.rho) continue;  // e never runs there
      RefSample ref;
      ref.p = Vec2(1.0, -0.5);
      State home = s;
      home.q = sc.controller.q_star;
      home.x = home.y = home.theta = 0;
      Kinematics kh;
      compute_kinematics(sc.robot, home, kh);
      const Controls u = e_law({sc.robot, sc.controller, s, k}, ref, 0.0, 0.0, kh.p_em);
      const Vec2 v = ee_velocity(k, u);
      const Vec2 cmd = ref.p - k.p_e;  // k_e (p_ref - p_e), then saturated and scaled
      EXPECT_NEAR(cross(v, cmd), 0.0, 1e-9 * cmd.norm());
      EXPECT_GT(v.dot(cmd), 0.0);
      EXPECT_LE(v.norm(), sc.controller.v_e_max + 1e-12);
      EXPECT_EQ(u.u_v == 0.0 && u.u_w == 0.0, !assist);
    }
  }
}

TEST_P(LawTest, EveryLawRespectsTheInputBounds) {
  std::mt19937 rng(17);
  ControllerParams& p = sc.controller;
  p.u_v_max = 0.3;
  p.u_w_max = 0.2;
  p.u_q_max.setConstant(0.25);
  for (int trial = 0; trial < 500; ++trial) {
    const State s = random_state(rng);
    Kinematics k;
    compute_kinematics(sc.robot, s, k);
    RefSample ref;
    ref.p = Vec2(3.0, 3.0);
    const LawInput in{sc.robot, p, s, k};
    for (const Controls& u : {m_law(in), p_law(in, 1.0), e_law(in, ref, 0.0, 0.0, Vec2(1, 0))}) {
      EXPECT_LE(std::abs(u.u_v), p.u_v_max + 1e-15);
      EXPECT_LE(std::abs(u.u_w), p.u_w_max + 1e-15);
      EXPECT_LE(u.u_q.cwiseAbs().maxCoeff(), 0.25 + 1e-15);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, LawTest, ::testing::Values("paper_3r", "prismatic_4"));

// The folded-arm law (docs/controller.md, "f = 0") on the two arms of
// tests/support/folded_arms.hpp.
using testing::folded_robot;

// A state of `sc` with ||f|| < eps^m: q2 within `spread` of its fold.
State folded_state(const Scenario& sc, bool prismatic, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s = sc.initial;
  s.theta = std::numbers::pi * u(rng);
  s.q[0] = std::numbers::pi * u(rng);
  s.q[1] = (prismatic ? 0.0 : std::numbers::pi) + spread * u(rng);
  return s;
}

TEST(FoldedArmLaw, HoldsTheEndEffectorWithinItsSlip) {
  for (bool prismatic : {false, true}) {
    const Scenario sc = folded_robot(prismatic);
    std::mt19937 rng(23);
    int moving = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      // ||f|| up to 0.049 m < eps^m on both arms (2R: 1.4 sin(0.035)), and
      // some states at f = 0 to rounding.
      const double spread = prismatic ? 0.049 : 0.07;
      const State s = folded_state(sc, prismatic, rng, trial % 10 == 0 ? 1e-12 : spread);
      Kinematics k;
      compute_kinematics(sc.robot, s, k);
      ASSERT_LT(k.f_norm(), sc.controller.eps_m);
      const Controls u = m_law({sc.robot, sc.controller, s, k});
      ASSERT_TRUE(u.u_q.allFinite() && std::isfinite(u.u_v) && std::isfinite(u.u_w));
      EXPECT_LE(ee_velocity(k, u).norm(), 1.21 * kFoldSlip + 1e-15)
          << (prismatic ? "PR" : "2R") << " ||f|| " << k.f_norm() << " align " << k.align;
      moving += std::abs(u.u_w) > 1e-3 || std::abs(u.u_q[1]) > 1e-3;
    }
    EXPECT_GT(moving, 1500) << "the law must turn or unfold in most folded states";
  }
}

TEST(FoldedArmLaw, TurnsTheUnfoldingOntoTheHeadingThenUnfolds) {
  // The PR arm at f = 0 with its slide at 30 degrees to the heading: q2's EE
  // velocity lies across the heading, so the law turns the platform (about
  // p_j, the arm fixed in the world) toward the slide and barely unfolds.
  const Scenario sc = folded_robot(true);
  const ControllerParams& p = sc.controller;
  State s = sc.initial;
  s.theta = 0.0;
  s.q[0] = 0.5;
  Kinematics k;
  compute_kinematics(sc.robot, s, k);
  ASSERT_LT(k.f_norm(), 1e-12);
  const Controls turning = m_law({sc.robot, p, s, k});
  EXPECT_GT(turning.u_w, 0.0) << "turn toward the slide (theta up to q1)";
  EXPECT_NEAR(turning.u_q[0], -turning.u_w, 1e-12) << "the arm keeps its world heading";
  EXPECT_LT(std::abs(turning.u_q[1]), 1e-6) << "no unfolding across the heading at f = 0";
  // Once the slide lies along the heading, q2 unfolds and the platform backs
  // off at the same speed, holding the EE: at f = 0 slowly (|align| grows
  // at most at (|align| + mu) / dtau^t), at ||f|| = 0.045 m at the full
  // k_m (q2* - q2). q1 = q1* = 0 here, so the arm does not turn.
  ControllerParams along = p;
  along.q_star[0] = 0.0;
  s.theta = 0.2;
  s.q[0] = 0.0;
  s.q[1] = 0.0;
  compute_kinematics(sc.robot, s, k);
  const Controls starting = m_law({sc.robot, along, s, k});
  EXPECT_GT(starting.u_q[1], 0.0);
  EXPECT_LT(starting.u_q[1], 1e-6);
  s.q[1] = 0.045;
  compute_kinematics(sc.robot, s, k);
  const Controls unfolding = m_law({sc.robot, along, s, k});
  EXPECT_NEAR(unfolding.u_q[1], p.k_m * (p.q_star[1] - s.q[1]), 1e-12);
  EXPECT_NEAR(unfolding.u_v, -unfolding.u_q[1], 1e-12);
  EXPECT_NEAR(unfolding.u_w, 0.0, 1e-9);
  EXPECT_NEAR(unfolding.u_q[0], 0.0, 1e-9);
}

TEST(FoldedArmLaw, IsContinuousAtTheEdgeOfTheRegion) {
  // ||f|| = eps^m, where (18) takes over: the 2R arm at q2 with
  // 2 l cos(q2 / 2) = eps^m, and the PR arm at q2 = eps^m, approached from
  // both sides, at headings where |align| is small and large.
  for (bool prismatic : {false, true}) {
    const Scenario sc = folded_robot(prismatic);
    const double e = sc.controller.eps_m;
    const double edge = prismatic ? e : 2.0 * std::acos(e / 1.4);
    for (double theta : {0.0, 0.7, 1.5, 2.9}) {
      State s = sc.initial;
      s.theta = theta;
      s.q[0] = 0.2;
      Kinematics k_in, k_out;
      s.q[1] = edge + (prismatic ? -1e-9 : 1e-9);
      compute_kinematics(sc.robot, s, k_in);
      const Controls in = m_law({sc.robot, sc.controller, s, k_in});
      s.q[1] = edge + (prismatic ? 1e-9 : -1e-9);
      compute_kinematics(sc.robot, s, k_out);
      const Controls out = m_law({sc.robot, sc.controller, s, k_out});
      ASSERT_LT(k_in.f_norm(), e);
      ASSERT_GT(k_out.f_norm(), e);
      EXPECT_NEAR(in.u_v, out.u_v, 1e-6) << theta;
      EXPECT_NEAR(in.u_w, out.u_w, 1e-6) << theta;
      EXPECT_LT((in.u_q - out.u_q).cwiseAbs().maxCoeff(), 1e-6) << theta;
    }
  }
}

TEST(JointError, OnlyTheFirstJointWraps) {
  VecQ q(3), star(3);
  q << 3.0, 2.0, -2.0;
  star << -3.0, -2.0, 2.0;
  const VecQ e = joint_error_to_star(q, star);
  EXPECT_NEAR(e[0], 2 * std::numbers::pi - 6.0, 1e-12);  // the short way round
  EXPECT_DOUBLE_EQ(e[1], -4.0);                          // through the feasible interval, not across the limit
  EXPECT_DOUBLE_EQ(e[2], 4.0);
}

TEST(TransitionGain, MeetsTheConditionsOfEquation23) {
  const double dtau = 0.05;
  EXPECT_DOUBLE_EQ(transition_gain(0.0, dtau), 1.0);
  EXPECT_DOUBLE_EQ(transition_gain(dtau, dtau), 0.0);
  EXPECT_DOUBLE_EQ(transition_gain(2 * dtau, dtau), 1.0);
  double prev = 1.0;
  for (int i = 1; i <= 1000; ++i) {
    const double tau = 2 * dtau * i / 1000.0;
    const double g = transition_gain(tau, dtau);
    EXPECT_GE(g, 0.0);
    EXPECT_LE(g, 1.0);
    EXPECT_LE(std::abs(g - prev), (2 * dtau / 1000.0) / dtau + 1e-12);  // Lipschitz 1/dtau
    prev = g;
  }
}

TEST(InputBounds, ScalesUniformlyOnlyWhenNeeded) {
  ControllerParams p;
  p.u_v_max = 1.0;
  p.u_w_max = 1.0;
  p.u_q_max = VecQ::Constant(2, 1.0);
  Controls c;
  c.u_v = 0.5;
  c.u_w = -0.25;
  c.u_q = VecQ::Constant(2, 0.5);
  EXPECT_DOUBLE_EQ(bound_scale(c, p), 1.0);
  c.u_q[1] = -4.0;
  const Controls before = c;
  apply_input_bounds(c, p);
  EXPECT_DOUBLE_EQ(c.u_q[1], -1.0);
  EXPECT_DOUBLE_EQ(c.u_v / before.u_v, 0.25);
  EXPECT_DOUBLE_EQ(c.u_w / before.u_w, 0.25);
}

}  // namespace
}  // namespace mm

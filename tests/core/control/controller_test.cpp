// The mode machine: the first mode (docs/controller.md, "Where mmsim departs": the first mode), the t timing and the p
// rotation direction that keeps q1 moving the way m moved it (docs/controller.md, "Where mmsim departs": p's turning
// direction).
#include "core/control/controller.hpp"

#include <gtest/gtest.h>

#include "core/control/mode_laws.hpp"
#include "core/control/switching.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"

namespace mm {
namespace {

Mode first_mode(const Scenario& sc) {
  Simulation sim(sc);
  return sim.mode().mode;
}

TEST(InitialMode, IsEWhenTheArmIsWellConditioned) { EXPECT_EQ(first_mode(load_scenario_arg("paper_3r")), Mode::E); }

TEST(InitialMode, IsMWhenSwitchingConditionTwelveHoldsAtStart) {
  // q3 close to 0 stretches the 3R arm: ||J^+|| >= rho' at t = 0.
  Scenario sc = load_scenario_arg("paper_3r", {{"joints.2.q0", "0.02"}, {"joints.3.q0", "0.02"}});
  Kinematics k;
  compute_kinematics(sc.robot, sc.initial, k);
  ASSERT_GE(k.jpinv(), sc.controller.rho_switch);
  ASSERT_GT(std::abs(k.align), sc.controller.eps_m_switch);
  EXPECT_EQ(first_mode(sc), Mode::M);
}

TEST(InitialMode, IsPWhenAlsoAlignIsSmall) {
  // Stretched arm pointing sideways: (12) and (17) both hold.
  Scenario sc =
      load_scenario_arg("paper_3r", {{"joints.1.q0", "1.5707963"}, {"joints.2.q0", "0.02"}, {"joints.3.q0", "0.02"}});
  Kinematics k;
  compute_kinematics(sc.robot, sc.initial, k);
  ASSERT_LE(std::abs(k.align), sc.controller.eps_m_switch);
  EXPECT_EQ(first_mode(sc), Mode::P);
}

TEST(Transition, LastsTwoDtauAndAlternatesTheLaws) {
  const Scenario sc = load_scenario_arg("paper_3r");
  Simulation sim(sc);
  while (sim.mode().mode != Mode::T) sim.step();
  const double start = sim.time();
  const Mode to = sim.mode().to;
  int steps = 0;
  while (sim.mode().mode == Mode::T) {
    sim.step();
    ++steps;
  }
  EXPECT_EQ(sim.mode().mode, to);
  EXPECT_NEAR(sim.time() - start, 2 * sc.controller.dtau_t, 1e-9);
  EXPECT_EQ(steps, 2 * sim.controller().half_steps());
}

TEST(Transition, ControlsVanishAtTheMiddleOfT) {
  const Scenario sc = load_scenario_arg("paper_3r");
  Simulation sim(sc);
  while (sim.mode().mode != Mode::T) sim.step();
  double smallest = 1e9, at_start = 0;
  at_start = sim.controls().u_q.norm();
  while (sim.mode().mode == Mode::T) {
    smallest = std::min(smallest, sim.controls().u_q.norm());
    sim.step();
  }
  EXPECT_GT(at_start, 0.1);
  // g = 0 at dtau; the controls are evaluated at mid-step, half a step away.
  EXPECT_LT(smallest, at_start * (0.5 / sim.controller().half_steps()) * 1.5);
}

TEST(PlatformDirection, KeepsQ1MovingTheWayMMovesIt) {
  const Scenario sc = load_scenario_arg("paper_3r");
  for (double q1 : {-2.5, -0.5, 0.3, 1.5, 3.0}) {
    State s = sc.initial;
    s.q[0] = q1;
    Kinematics k;
    compute_kinematics(sc.robot, s, k);
    const double dir = p_direction(k, s.q, sc.controller, 0.5);
    const Controls m = m_law({sc.robot, sc.controller, s, k});
    const Controls p = p_law({sc.robot, sc.controller, s, k}, dir);
    if (std::abs(m.u_q[0]) < 1e-9) continue;
    EXPECT_GT(m.u_q[0] * p.u_q[0], 0.0) << "q1 = " << q1;
  }
}

TEST(PlatformExit, IsReachableForAFoldedArm) {
  const Scenario sc = load_scenario_arg("paper_3r");
  Kinematics k;
  k.f = Vec2(0.3, 0.0);  // shorter than delta_p = 0.4: |align| <= ||f|| in p
  const double exit = p_exit_threshold(k, sc.controller);
  EXPECT_LT(exit, 0.3);
  EXPECT_GT(exit, sc.controller.eps_m_switch);
  k.f = Vec2(0.0, 2.0);
  EXPECT_DOUBLE_EQ(p_exit_threshold(k, sc.controller), sc.controller.delta_p);
  // Folded below eps^m' itself: still reachable, and above the (effective)
  // threshold that sends m to p.
  k.f = Vec2(0.1, 0.0);
  const double folded = p_exit_threshold(k, sc.controller);
  EXPECT_LT(folded, 0.1);
  EXPECT_GT(folded, effective_eps_m_switch(k, sc.controller));
}

// A new dtau^t in the middle of t keeps g where it was (no jump).
TEST(Transition, NewDtauMidwayKeepsTheRamp) {
  const Scenario sc = load_scenario_arg("paper_3r");
  Simulation sim(sc);
  while (sim.mode().mode != Mode::T) sim.step();
  for (int i = 0; i < 20; ++i) sim.step();  // 20 of 50 steps into the first half
  const Controls before = sim.controls();
  ControllerParams p = sim.controller().params();
  p.dtau_t = 0.02;
  sim.set_controller_params(p);
  EXPECT_EQ(sim.mode().mode, Mode::T);
  EXPECT_EQ(sim.mode().t_step, 8);  // 20 / 50 of the way, now of 20 steps
  const double jump = (sim.controls().u_q - before.u_q).cwiseAbs().maxCoeff();
  EXPECT_LT(jump, 0.1) << "the controls jumped on the edit";
}

}  // namespace
}  // namespace mm

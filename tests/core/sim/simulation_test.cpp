// Whole runs of the shipped scenarios: every guarantee at every step, the
// Fig. 8 pattern of the paper's example, determinism, Remark 3 on paths,
// and live edits.
#include "core/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <limits>

#include <sstream>

#include "core/control/conditions.hpp"
#include "core/control/q_star_fit.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/sim/trace_writer.hpp"
#include "support/folded_arms.hpp"
#include "support/guarantee_checker.hpp"

namespace mm {
namespace {

struct Interval {
  char mode;
  double start, end;
  double max_jpinv;
};

// Runs the scenario to its duration under the guarantee checker and
// returns the mode intervals.
std::vector<Interval> run_checked(const Scenario& sc, testing::GuaranteeChecker& check, Simulation& sim) {
  std::vector<Interval> iv;
  auto record = [&] {
    check.observe(sim);
    const char m = mode_char(sim.mode().mode);
    if (iv.empty() || iv.back().mode != m) iv.push_back({m, sim.time(), sim.time(), 0.0});
    iv.back().end = sim.time();
    iv.back().max_jpinv = std::max(iv.back().max_jpinv, sim.kinematics().jpinv());
  };
  record();
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    record();
  }
  return iv;
}

// Runs sc to its duration under the checker: no violation, and it ends
// converged in e. Returns the checker for further assertions.
testing::GuaranteeChecker expect_guarded_convergence(const Scenario& sc) {
  Simulation sim(sc);
  testing::GuaranteeChecker check(sc);
  run_checked(sc, check, sim);
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_EQ(sim.mode().mode, Mode::E);
  EXPECT_LE(sim.tracking_error(), sc.sim.tolerance);
  return check;
}

TEST(PaperScenario, KeepsEveryGuaranteeAndConverges) {
  const testing::GuaranteeChecker check = expect_guarded_convergence(load_scenario_arg(""));
  // The EE is still in m and p to integration accuracy, far below 1e-5 m.
  EXPECT_LT(check.max_drift_mp, 1e-6);
}

// Fig. 8: the arm reaches out until ||J^+|| = rho' = 4 at about t = 1.1-1.2 s
// (docs/controller.md), ||J^+|| then approaches 5 in m, the platform turns twice (two p
// intervals), and the EE converges after three e intervals.
TEST(PaperScenario, ReproducesFigure8Pattern) {
  const Scenario sc = load_scenario_arg("");
  Simulation sim(sc);
  testing::GuaranteeChecker check(sc);
  const std::vector<Interval> iv = run_checked(sc, check, sim);
  ASSERT_GE(iv.size(), 3u);
  EXPECT_EQ(iv[0].mode, 'e');
  EXPECT_EQ(iv[1].mode, 't');
  const double first_switch = iv[1].start;
  EXPECT_GT(first_switch, 1.0);
  EXPECT_LT(first_switch, 1.3);
  // The switch fires at rho' or, from the predicted rate, a little before.
  EXPECT_GT(iv[0].max_jpinv, 3.7);
  EXPECT_LE(iv[0].max_jpinv, sc.controller.rho_switch);
  EXPECT_EQ(iv[2].mode, 'm');
  EXPECT_GT(iv[2].max_jpinv, 4.0);  // it rises on toward rho while in m
  int e = 0, p = 0;
  for (const Interval& x : iv) {
    e += x.mode == 'e';
    p += x.mode == 'p';
  }
  EXPECT_EQ(e, 3);
  EXPECT_EQ(p, 2);
  EXPECT_EQ(iv.back().mode, 'e');
  EXPECT_LE(sim.tracking_error(), sc.sim.tolerance);
}

std::string trace_of(const Scenario& sc, long steps) {
  std::ostringstream out;
  mm::Run sim(sc);
  TraceWriter tw(out, sim.spec());
  tw.write_header();
  tw.write_row(sim);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    tw.write_row(sim);
  }
  return out.str();
}

// The sim carries the headings from step to step; they must stay what the
// state says, between and at the periodic fresh computations.
TEST(PaperScenario, KinematicsStayTheStatesOwn) {
  const Scenario sc = load_scenario_arg("");
  Simulation sim(sc);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    Kinematics fresh;
    compute_kinematics(sc.robot, sim.state(), fresh);
    worst = std::max(worst, (fresh.p_e - sim.kinematics().p_e).norm());
    worst = std::max(worst, std::abs(fresh.align - sim.kinematics().align));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(PaperScenario, IdenticalRunsGiveByteIdenticalTraces) {
  const Scenario sc = load_scenario_arg("");
  const std::string a = trace_of(sc, 8000), b = trace_of(sc, 8000);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
}

// The caller's desired EE velocity (control/e_law_hook.hpp) replaces only
// the built-in one: the built-in formula through the hook gives the same
// run, bit for bit; it is told the time of the step's midpoint; and a
// far too fast one is still saturated, bounded and guarded.
struct HookCalls {
  double k_e = 1.0;
  double gain = 0.0;  // 0: the built-in formula; else gain * (p_ref - p_e) unsaturated
  long calls = 0;
  double last_t = -1.0;
};

Vec2 desired(void* context, const EDesiredQuery& q) {
  auto& h = *static_cast<HookCalls*>(context);
  ++h.calls;
  h.last_t = q.t;
  return h.gain == 0.0 ? Vec2(h.k_e * (q.ref.p - q.kin.p_e)) : Vec2(h.gain * (q.ref.p - q.kin.p_e));
}

TEST(EDesiredHook, TheBuiltInFormulaThroughTheHookGivesTheSameRun) {
  const Scenario sc = load_scenario_arg("");  // a set-point: no feed-forward
  HookCalls calls{sc.controller.k_e};
  Simulation hooked(sc), plain(sc);
  hooked.set_e_desired({&desired, &calls});
  hooked.reset();
  for (int k = 0; k < 4000; ++k) {
    hooked.step();
    plain.step();
    ASSERT_EQ(hooked.state().q, plain.state().q) << "step " << k;
    ASSERT_EQ(hooked.controls().u_q, plain.controls().u_q) << "step " << k;
    ASSERT_EQ(hooked.mode().mode, plain.mode().mode) << "step " << k;
    // In e the law was last evaluated at the midpoint of the coming step.
    if (hooked.mode().mode == Mode::E) {
      ASSERT_EQ(calls.last_t, hooked.time() + 0.5 * sc.sim.dt) << "step " << k;
    }
  }
  EXPECT_GT(calls.calls, 1000);
}

TEST(EDesiredHook, AFarTooFastLawIsBoundedAndKeepsEveryGuarantee) {
  const Scenario sc = load_scenario_arg("");
  HookCalls calls{sc.controller.k_e, 50.0};
  Simulation sim(sc);
  sim.set_e_desired({&desired, &calls});
  sim.reset();
  testing::GuaranteeChecker check(sc);
  check.observe(sim);
  double max_speed = 0.0;
  Vec2 ee = sim.kinematics().p_e;
  for (int k = 0; k < 20000; ++k) {
    const bool in_e = sim.mode().mode == Mode::E;
    sim.step();
    check.observe(sim);
    if (in_e && sim.mode().mode == Mode::E) {
      max_speed = std::max(max_speed, (sim.kinematics().p_e - ee).norm() / sc.sim.dt);
    }
    ee = sim.kinematics().p_e;
  }
  EXPECT_LE(max_speed, sc.controller.v_e_max * (1 + 1e-6));
  EXPECT_GT(max_speed, 0.5 * sc.controller.v_e_max);
  // Continuity is not promised for any law, only the guarantees.
  for (const testing::Violation& v : check.violations()) {
    EXPECT_NE(v.what.find("jump"), std::string::npos) << "t = " << v.t << ": " << v.what;
  }
}

// A law that answers NaN now and then: the EE holds in those steps, and the
// state stays finite with every guarantee kept.
Vec2 sometimes_nan(void* context, const EDesiredQuery& q) {
  auto& calls = *static_cast<long*>(context);
  if (++calls % 7 == 0) return Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);
  return 1.0 * (q.ref.p - q.kin.p_e);
}

TEST(EDesiredHook, ANonFiniteAnswerHoldsTheEEInsteadOfPoisoningTheControls) {
  const Scenario sc = load_scenario_arg("");
  long calls = 0;
  Simulation sim(sc);
  sim.set_e_desired({&sometimes_nan, &calls});
  sim.reset();
  testing::GuaranteeChecker check(sc);
  check.observe(sim);
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    ASSERT_TRUE(sim.finite()) << "step " << k;
    ASSERT_TRUE(sim.controls().u_q.allFinite()) << "step " << k;
    check.observe(sim);
  }
  EXPECT_GT(calls, 100);
  for (const testing::Violation& v : check.violations()) {
    EXPECT_NE(v.what.find("jump"), std::string::npos) << "t = " << v.t << ": " << v.what;
  }
}

TEST(PrismaticScenario, KeepsEveryGuaranteeAndConverges) {
  const Scenario sc = load_scenario_arg("prismatic_4");
  Simulation sim(sc);
  testing::GuaranteeChecker check(sc);
  const auto iv = run_checked(sc, check, sim);
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_GT(iv.size(), 1u) << "the run should switch at least once";
  EXPECT_EQ(sim.mode().mode, Mode::E);
  EXPECT_LE(sim.tracking_error(), sc.sim.tolerance);
}

// Remark 3: on a path, s advances only in e and the first half of e -> t,
// so the error vector is frozen in m and p; the checker tests the freeze.
TEST(PathFollowing, CircleKeepsGuaranteesAndTracksInE) {
  Scenario circle = load_scenario_arg("");
  circle.path.kind = PathKind::Circle;
  circle.path.center = Vec2(0.5, 0.5);
  circle.path.radius = 1.0;
  circle.path.speed = 0.2;
  circle.sim.duration = 40.0;
  Simulation sim(circle);
  testing::GuaranteeChecker check(circle);
  double s_in_e = 0.0, s_elsewhere = 0.0, worst_late_error_in_e = 0.0;
  double last_s = 0.0;
  check.observe(sim);
  const long steps = std::lround(circle.sim.duration / circle.sim.dt);
  for (long k = 0; k < steps; ++k) {
    const Mode before = sim.mode().mode;
    sim.step();
    check.observe(sim);
    (before == Mode::E ? s_in_e : s_elsewhere) += sim.path_s() - last_s;
    last_s = sim.path_s();
    if (sim.mode().mode == Mode::E && sim.time() > 30.0) {
      worst_late_error_in_e = std::max(worst_late_error_in_e, sim.tracking_error());
    }
  }
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_GT(s_in_e, 1.0);
  // Only the first half of e -> t adds to s outside e: at most path speed *
  // dtau / 2 per transition.
  EXPECT_LT(s_elsewhere, 0.2 * 0.05 * 0.5 * 20);
  EXPECT_LT(worst_late_error_in_e, 0.02);
}

TEST(LiveEdits, NewTargetIsReachedWithoutViolations) {
  const Scenario sc = load_scenario_arg("");
  Simulation sim(sc);
  testing::GuaranteeChecker check(sc);
  check.observe(sim);
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    check.observe(sim);
  }
  sim.set_target(Vec2(-1.0, 1.5));
  for (int k = 0; k < 40000 && !(sim.mode().mode == Mode::E && sim.tracking_error() < 1e-3); ++k) {
    sim.step();
    check.observe(sim);
  }
  EXPECT_NEAR(sim.kinematics().p_e.x(), -1.0, 1e-3);
  EXPECT_NEAR(sim.kinematics().p_e.y(), 1.5, 1e-3);
  // A moved set-point may change the e command at once (a step in the
  // reference), so only the guarantees other than continuity are asserted.
  for (const auto& v : check.violations()) {
    EXPECT_NE(v.what.find("jumped"), std::string::npos) << v.t << ": " << v.what;
  }
}

// An arm folded so far that |align| <= ||f|| < eps^m': p could never reach
// its exit with the configured thresholds (docs/controller.md, "Folded arms and p"); the effective eps^m'
// keeps both p and m moving, and the run converges with every guarantee.
TEST(FoldedArm, ConvergesWithoutStickingInP) {
  Scenario sc = load_scenario_arg("", {{"joints.2.q0", "2.0"}, {"joints.3.q0", "2.0"}});
  sc.sim.duration = 60.0;
  Kinematics k0;
  compute_kinematics(sc.robot, sc.initial, k0);
  ASSERT_LT(k0.f_norm(), sc.controller.eps_m_switch);
  expect_guarded_convergence(sc);
}

// Narrowing a joint limit past the current angle (a live edit): q* is moved
// inside the new range, the controller leaves e, brings q back into F along
// the straight line to q*, and the run still converges.
TEST(LiveEdits, NarrowedLimitBringsQBackIntoF) {
  const Scenario sc = load_scenario_arg("");
  Simulation sim(sc);
  for (int k = 0; k < 3000; ++k) sim.step();
  Robot narrowed = sim.robot_spec().robot;
  const double q2 = sim.state().q[1];
  narrowed.joints[1].min = q2 + 0.3;  // q2 is now 0.3 rad outside F
  narrowed.joints[1].max = q2 + 1.2;
  ControllerParams p = sim.controller().params();
  const std::string message = fit_q_star_to_limits(narrowed, p);
  EXPECT_NE(message.find("q*2"), std::string::npos) << message;
  // The fitted q* passes the paper's conditions for the new limits.
  for (const Condition& c : check_conditions(narrowed, p, sim.state(), sc.sim.dt, sc.sim.duration)) {
    if (c.key.find("q_star") != std::string::npos) {
      EXPECT_TRUE(c.ok) << c.rule << " " << c.detail;
    }
  }
  sim.set_joint_limits(narrowed);
  sim.set_controller_params(p);
  EXPECT_LT(sim.kinematics().d_feas, 0.0);
  double back_in = -1.0;
  bool left_again = false;
  for (int k = 0; k < 60000; ++k) {
    sim.step();
    ASSERT_TRUE(sim.state().q.allFinite() && std::isfinite(sim.controls().u_v));
    const double d = sim.kinematics().d_feas;
    if (back_in < 0 && d >= sc.controller.eps_e) back_in = sim.time();
    if (back_in >= 0 && d < sc.controller.eps_e) left_again = true;
    if (sim.mode().mode == Mode::E && sim.tracking_error() <= sc.sim.tolerance) break;
  }
  EXPECT_GT(back_in, 0.0) << "q never came back into F";
  EXPECT_FALSE(left_again) << "(11) broken again after q came back";
  EXPECT_LE(sim.tracking_error(), sc.sim.tolerance);
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

// f = 0 at t = 0 (docs/controller.md, "f = 0"), on the two arms of
// tests/support/folded_arms.hpp. m turns the platform until the arm's
// unfolding lies along the heading, then unfolds with the platform backing
// off: the EE moves less than 1e-6 m in m and p, with no exemption, the run
// monitor and the independent checker agree, and the run converges.
class FZero : public ::testing::TestWithParam<bool> {};

TEST_P(FZero, FoldedStartUnfoldsWithTheEndEffectorHeld) {
  const bool prismatic = GetParam();
  const Scenario sc = testing::folded_robot(prismatic);
  Simulation sim(sc);
  ASSERT_LT(sim.kinematics().f_norm(), 1e-12);
  testing::GuaranteeChecker check(sc);
  RobotMonitor monitor;
  check.observe(sim);
  monitor.observe(sim);
  int folded_m_steps = 0;
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    check.observe(sim);
    monitor.observe(sim);
    ASSERT_TRUE(sim.finite()) << "t = " << sim.time();
    folded_m_steps += sim.mode().mode == Mode::M && sim.kinematics().f_norm() < sc.controller.eps_m;
  }
  EXPECT_GT(folded_m_steps, 100) << "the run must spend time in m with ||f|| < eps^m";
  EXPECT_TRUE(check.violations().empty()) << check.report();
  EXPECT_LT(check.max_drift_mp, 1e-6);
  const RobotSummary& sum = monitor.summary();
  EXPECT_LT(sum.max_ee_drift_mp, 1e-6);
  EXPECT_TRUE(sum.guarantees_kept());
  EXPECT_EQ(sim.mode().mode, Mode::E);
  EXPECT_LT(sim.tracking_error(), sc.sim.tolerance);
}

INSTANTIATE_TEST_SUITE_P(Arms, FZero, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "PrArmSlideAtZero" : "TwoRFoldedAtPi"; });

}  // namespace
}  // namespace mm

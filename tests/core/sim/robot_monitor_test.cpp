// The run monitor (src/core/sim/robot_monitor.hpp) reports every broken
// guarantee with its first time, worst value and step count, and keeps
// quiet on a run that keeps them. Breaches are forced by live edits that
// the loader would refuse (the window validates those; the monitor must
// still see what the sim does).
#include "core/sim/robot_monitor.hpp"

#include <gtest/gtest.h>

#include "core/io/scenario_loader.hpp"
#include "core/control/conditions.hpp"
#include "core/sim/summary_format.hpp"

namespace mm {
namespace {

RobotSummary run(Simulation& sim, long steps) {
  RobotMonitor m;
  m.observe(sim);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    m.observe(sim);
  }
  return m.summary();
}

const Breach& of(const RobotSummary& s, Guarantee g) { return s.broken[static_cast<int>(g)]; }

TEST(RobotMonitor, ThePaperRunKeepsEveryGuarantee) {
  Simulation sim(load_scenario_arg("paper_3r"));
  const RobotSummary s = run(sim, 20000);
  EXPECT_TRUE(s.guarantees_kept());
  EXPECT_TRUE(s.ok());
  EXPECT_NE(robot_summary_json(s).find("\"ok\": true, \"guarantees_kept\": true, \"violations\": []"),
            std::string::npos);
}

// rho below ||J^+(q0)|| = 1.69: (10) is broken from the first state in e.
TEST(RobotMonitor, ReportsTenWithTimeAndWorstValue) {
  Scenario sc = load_scenario_arg("paper_3r");
  Simulation sim(sc);
  ControllerParams p = sim.controller().params();
  p.rho = 1.2;
  p.rho_switch = 1.1;
  sim.set_controller_params(p);
  const RobotSummary s = run(sim, 100);
  const Breach& b = of(s, Guarantee::Rho);
  ASSERT_GT(b.steps, 0);
  EXPECT_DOUBLE_EQ(b.t_first, 0.0);
  EXPECT_GT(b.worst, 1.2);
  EXPECT_FALSE(s.ok());
  const std::string j = robot_summary_json(s);
  EXPECT_NE(j.find("\"guarantee\": \"(10)"), std::string::npos) << j;
  EXPECT_NE(robot_summary_text(s).find("GUARANTEE BROKEN"), std::string::npos);
}

// eps^e above d(q0, F^c) = 0.594: (11) is broken at every state.
TEST(RobotMonitor, ReportsElevenInEveryMode) {
  Simulation sim(load_scenario_arg("paper_3r"));
  ControllerParams p = sim.controller().params();
  p.eps_e = 0.7;
  p.eps_e_switch = 0.8;
  sim.set_controller_params(p);
  const RobotSummary s = run(sim, 50);
  EXPECT_EQ(of(s, Guarantee::EpsE).steps, 51);
  EXPECT_NEAR(of(s, Guarantee::EpsE).worst, s.min_d_feas, 1e-12);
}

// A far target with q2 held to 1.5 +- 0.5 rad: the inchworm (e runs into the
// limit, m brings the arm back to q*, again). The monitor counts the
// cycles, the progress per e interval and the shortest e interval after m.
std::vector<Override> inchworm(const std::string& delta_m) {
  return {{"joints.2.min", "1.0"}, {"joints.2.max", "2.0"}, {"target.x", "-4"},
          {"target.y", "3"},       {"sim.duration", "60"},  {"controller.delta_m_switch", delta_m}};
}

TEST(RobotMonitor, CountsTheInchwormAndItsShortestEInterval) {
  Simulation sim(load_scenario_arg("paper_3r", inchworm("0.05")));
  RobotMonitor m;
  m.observe(sim);
  // The e intervals, timed here from the modes alone.
  int cycles = 0;
  double shortest = 1e300, start = 0.0;
  bool after_m = false;
  Mode last = sim.mode().mode, before_t = last;
  for (long k = 0; k < 60000; ++k) {
    sim.step();
    m.observe(sim);
    const Mode now = sim.mode().mode;
    if (now == last) continue;
    if (now == Mode::T) before_t = last;
    if (now == Mode::E) {
      start = sim.time();
      after_m = before_t == Mode::M;
    } else if (last == Mode::E) {
      ++cycles;
      if (after_m) shortest = std::min(shortest, sim.time() - start);
    }
    last = now;
  }
  const RobotSummary& s = m.summary();
  EXPECT_TRUE(s.guarantees_kept());
  EXPECT_GE(s.cycles, 3);
  EXPECT_EQ(s.cycles, cycles);
  EXPECT_NEAR(s.shortest_e, shortest, 1e-9);
  EXPECT_GT(s.progress_per_e, 0.0);
  EXPECT_NE(s.shortest_e_rule, EExit::None);
  // The bound the monitor holds it to is the loader's, and it held.
  const DwellBound b = dwell_bound(sim.robot_spec().robot, sim.controller().params(), 0.001);
  EXPECT_TRUE(std::isnan(s.shortest_e_bound) || s.shortest_e >= s.shortest_e_bound) << s.shortest_e_bound;
  EXPECT_GT(b.distance, 0.001);
  const std::string text = robot_summary_text(s);
  EXPECT_NE(text.find("inchworm         " + std::to_string(s.cycles) + " e-m cycles, "), std::string::npos) << text;
}

// An e interval shorter than the T_min it was promised is a breach. Made
// here by a live edit inside each m -> t -> e: delta^m' shrinks after m
// handed over at the larger one, so the bound computed as e begins (with
// the small delta^m') promises more than the run can keep.
TEST(RobotMonitor, AnEIntervalShorterThanItsBoundIsABreach) {
  Simulation sim(load_scenario_arg("paper_3r", inchworm("0.29")));
  ControllerParams loose = sim.controller().params();
  ControllerParams tight = loose;
  tight.delta_m_switch = 0.001;
  RobotMonitor m;
  m.observe(sim);
  for (long k = 0; k < 60000 && m.summary().broken[static_cast<int>(Guarantee::Dwell)].steps == 0; ++k) {
    const ModeState& ms = sim.mode();
    const bool to_e = ms.mode == Mode::T && ms.from == Mode::M && ms.to == Mode::E;
    if (to_e && sim.controller().params().delta_m_switch != tight.delta_m_switch) sim.set_controller_params(tight);
    if (ms.mode == Mode::M && sim.controller().params().delta_m_switch != loose.delta_m_switch) {
      sim.set_controller_params(loose);
    }
    sim.step();
    m.observe(sim);
  }
  const Breach& b = of(m.summary(), Guarantee::Dwell);
  ASSERT_GT(b.steps, 0) << "no e interval fell short of its bound";
  EXPECT_LT(b.worst, dwell_bound(sim.robot_spec().robot, tight, 0.001).distance);
  EXPECT_NE(robot_summary_json(m.summary()).find("\"guarantee\": \"dwell time in e"), std::string::npos);
}

// The first e interval starts from q0, not from the ball about q* that
// the dwell bound assumes: q2 starts 0.151 from its limit and heads for
// it, so e ends at once, within its first steps, and that is no breach.
TEST(RobotMonitor, TheFirstEIntervalFromQ0IsExemptFromTheDwellBound) {
  Simulation sim(load_scenario_arg("paper_3r", {{"joints.2.q0", "1.943"}, {"joints.2.max", "2.0944"}}));
  RobotMonitor m;
  m.observe(sim);
  double first_e_end = -1.0;
  for (long k = 0; k < 5000; ++k) {
    sim.step();
    m.observe(sim);
    if (first_e_end < 0 && sim.mode().mode != Mode::E) first_e_end = sim.time();
  }
  ASSERT_GT(first_e_end, 0.0) << "the run should leave e";
  const DwellBound b = dwell_bound(sim.robot_spec().robot, sim.controller().params(), 0.001);
  ASSERT_LT(first_e_end, b.distance) << "the first e interval should be shorter than T_min, or it tests nothing";
  EXPECT_TRUE(m.summary().guarantees_kept()) << robot_summary_text(m.summary());
}

}  // namespace
}  // namespace mm

// The run monitor (src/core/sim/robot_monitor.hpp) reports every broken
// guarantee with its first time, worst value and step count, and keeps
// quiet on a run that keeps them. Breaches are forced by live edits that
// the loader would refuse (the window validates those; the monitor must
// still see what the sim does).
#include "core/sim/robot_monitor.hpp"

#include <gtest/gtest.h>

#include "core/io/scenario_loader.hpp"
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

}  // namespace
}  // namespace mm

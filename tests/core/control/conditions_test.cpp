// The paper's conditions on the parameters: the paper's own values pass,
// and each broken rule is reported against its key.
#include "core/control/conditions.hpp"

#include <gtest/gtest.h>

#include "core/scenario/scenario_loader.hpp"

namespace mm {
namespace {

std::vector<Condition> failed_errors(const Scenario& sc) {
  std::vector<Condition> out;
  for (const Condition& c : check_conditions(sc.robot, sc.controller, sc.initial, sc.sim.dt)) {
    if (!c.ok && c.severity == Severity::Error) out.push_back(c);
  }
  return out;
}

TEST(Conditions, PaperValuesAreAccepted) {
  const Scenario sc = load_scenario_arg("paper_3r");
  EXPECT_TRUE(failed_errors(sc).empty());
  EXPECT_DOUBLE_EQ(sc.controller.rho, 5.0);
  EXPECT_DOUBLE_EQ(sc.controller.rho_switch, 4.0);
  EXPECT_DOUBLE_EQ(sc.controller.dtau_t, 0.05);
}

struct Broken {
  const char* key;
  const char* value;
  const char* reported_key;
};

class BrokenCondition : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenCondition, IsAnErrorNamingTheKey) {
  Scenario sc = load_scenario_arg("paper_3r");
  const Broken b = GetParam();
  const std::string key = b.key;
  const double v = std::stod(b.value);
  if (key == "rho_switch") sc.controller.rho_switch = v;
  if (key == "eps_e") sc.controller.eps_e = v;
  if (key == "eps_m_switch") sc.controller.eps_m_switch = v;
  if (key == "dtau_t") sc.controller.dtau_t = v;
  if (key == "q_star_straight") sc.controller.q_star[1] = sc.controller.q_star[2] = v;
  if (key == "q_star2") sc.controller.q_star[1] = v;
  if (key == "q0_2") sc.initial.q[1] = v;
  const auto errors = failed_errors(sc);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.front().key, b.reported_key) << errors.front().rule;
  EXPECT_FALSE(errors.front().detail.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BrokenCondition,
    ::testing::Values(Broken{"rho_switch", "5.0", "controller.rho_switch"},     // rho' < rho
                      Broken{"eps_e", "0.2", "controller.eps_e_switch"},         // eps^e < eps^e'
                      Broken{"eps_m_switch", "0.5", "controller.eps_m_switch"},  // eps^m' < delta^p
                      Broken{"dtau_t", "0.0001", "controller.dtau_t"},           // dtau >= dt
                      Broken{"q_star_straight", "0.01", "joints.q_star"},        // ||J^+(q*)|| < rho'
                      Broken{"q_star2", "2.0", "joints.1.q_star"},               // d(q*, F^c) > eps^e'
                      Broken{"q0_2", "2.5", "joints.1.q0"}));                    // q0 in F

TEST(Conditions, MarginConditionIsAWarningWhilePredictiveSwitchingIsOn) {
  Scenario sc = load_scenario_arg("paper_3r");
  sc.controller.u_q_max.setConstant(50.0);
  bool warned = false;
  for (const Condition& c : check_conditions(sc.robot, sc.controller, sc.initial, sc.sim.dt)) {
    if (!c.ok && c.rule.find("margin") != std::string::npos) {
      EXPECT_EQ(c.severity, Severity::Warning);
      warned = true;
    }
  }
  EXPECT_TRUE(warned);
  sc.controller.predictive_switch = false;
  EXPECT_FALSE(failed_errors(sc).empty());
}

}  // namespace
}  // namespace mm

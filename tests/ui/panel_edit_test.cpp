// Live edits in the panel (src/ui/panel_edit.hpp): an edit that breaks a
// rule is refused with the rule, and the drafts go back to what runs; a
// good edit after it is taken.
#include "ui/panel_edit.hpp"

#include <gtest/gtest.h>

#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm::ui {
namespace {

struct Fixture {
  mm::Run sim{load_scenario_arg("paper_3r")};
  PanelModel m;
  Fixture() { sync_drafts(sim, m); }
};

TEST(PanelEdit, ARejectedThresholdGoesBackToTheRunningValue) {
  Fixture f;
  f.m.draft.rho_switch = 10.0;
  EXPECT_FALSE(accept_edit(f.sim, f.m, "controller.rho_switch", "10"));
  EXPECT_EQ(f.m.rejected_key, "controller.rho_switch");
  EXPECT_NE(f.m.rejected_message.find("controller.rho_switch = 10 not applied: 0 < rho' < rho"), std::string::npos)
      << f.m.rejected_message;
  EXPECT_DOUBLE_EQ(f.m.draft.rho_switch, f.sim.robot(0).controller().params().rho_switch);
  EXPECT_DOUBLE_EQ(f.m.draft.rho_switch, 4.0);
  // The conditions shown are those of what runs: all hold.
  for (const Condition& c : f.m.conditions) EXPECT_TRUE(c.ok || c.severity == Severity::Warning) << c.rule;
}

TEST(PanelEdit, OneBadFieldDoesNotBlockTheNext) {
  Fixture f;
  f.m.draft.eps_e_switch = 0.01;  // below eps_e = 0.05
  EXPECT_FALSE(accept_edit(f.sim, f.m, "controller.eps_e_switch", "0.01"));
  f.m.draft.rho_switch = 3.5;
  EXPECT_TRUE(accept_edit(f.sim, f.m, "controller.rho_switch", "3.5"));
  EXPECT_TRUE(f.m.rejected_key.empty());
  EXPECT_DOUBLE_EQ(f.m.draft.rho_switch, 3.5);
  EXPECT_DOUBLE_EQ(f.m.draft.eps_e_switch, 0.15);
}

TEST(PanelEdit, AnInvertedJointLimitIsRefusedWithTheLoadersRule) {
  Fixture f;
  const double max_before = f.sim.robot(0).robot_spec().robot.joints[2].max;
  f.m.draft_robot.joints[2].max = -3.142;  // below min = -2.0944
  EXPECT_FALSE(accept_edit(f.sim, f.m, "joints.3.max", "-3.142"));
  EXPECT_NE(f.m.rejected_message.find("min must be < max"), std::string::npos) << f.m.rejected_message;
  EXPECT_DOUBLE_EQ(f.m.draft_robot.joints[2].max, max_before);
}

TEST(PanelEdit, ValuesObeyTheParameterTablesRule) {
  Fixture f;
  f.m.draft.k_e = -1.0;
  EXPECT_FALSE(accept_edit(f.sim, f.m, "controller.k_e", "-1"));
  EXPECT_NE(f.m.rejected_message.find("must be > 0"), std::string::npos) << f.m.rejected_message;
  EXPECT_DOUBLE_EQ(f.m.draft.k_e, 1.0);
}

TEST(PanelEdit, QStarIsEditableAndChecked) {
  Fixture f;
  f.m.draft.q_star[1] = 1.2;
  EXPECT_TRUE(accept_edit(f.sim, f.m, "joints.2.q_star", "1.2"));
  f.m.draft.q_star[1] = 2.09;  // within eps_e' of max = 2.0944
  EXPECT_FALSE(accept_edit(f.sim, f.m, "joints.2.q_star", "2.09"));
  EXPECT_NE(f.m.rejected_message.find("d(q*, F^c) > eps^e'"), std::string::npos) << f.m.rejected_message;
}

TEST(PanelEdit, JointLimitRuleNamesEveryInvertedJoint) {
  Robot r = load_scenario_arg("paper_3r").robot;
  EXPECT_TRUE(check_joint_limits(r).empty());
  r.joints[1].min = 3.0;
  r.joints[2].max = -3.0;
  const std::vector<Condition> bad = check_joint_limits(r);
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].key, "joints.2.min");
  EXPECT_EQ(bad[1].key, "joints.3.min");
}

// In a cooperative run the editors act on the chosen robot: its drafts,
// and its conditions, with the same rules as one robot's.
TEST(PanelEdit, TheChosenRobotsParametersAreEdited) {
  mm::Run run(load_run_arg("coop_bar", {{"robots.1.controller.rho_switch", "3.8"}}));
  PanelModel m;
  m.robot = 1;
  sync_drafts(run, m);
  EXPECT_EQ(m.draft.rho_switch, 3.8);
  m.draft.rho_switch = 10.0;  // above rho = 5: (12) needs rho' < rho
  EXPECT_FALSE(accept_edit(run, m, "controller.rho_switch", "10"));
  EXPECT_EQ(m.draft.rho_switch, 3.8) << "back to robot 1's value, not robot 0's";
  m.draft.rho_switch = 3.5;
  EXPECT_TRUE(accept_edit(run, m, "controller.rho_switch", "3.5"));
  m.robot = 0;
  sync_drafts(run, m);
  EXPECT_EQ(m.draft.rho_switch, run.robot(0).controller().params().rho_switch);
  EXPECT_NE(m.draft.rho_switch, 3.8);
}

}  // namespace
}  // namespace mm::ui

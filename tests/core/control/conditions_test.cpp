// The load-time conditions (docs/controller.md, "Load-time conditions"):
// the paper's values pass on the shipped robots, each rule broken alone
// (the others holding) is reported against its key with its severity, a
// message names the key the user set, and L_J bounds the true slope of
// sigma_min, prismatic joints included.
#include "core/control/conditions.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <set>

#include "core/model/kinematics.hpp"
#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/util/number_text.hpp"

namespace mm {
namespace {

std::vector<Condition> failed(const Scenario& sc) {
  std::vector<Condition> out;
  for (const Condition& c : check_conditions(sc.robot, sc.controller, sc.initial, sc.sim.dt, sc.sim.duration)) {
    if (!c.ok) out.push_back(c);
  }
  return out;
}

TEST(Conditions, PaperValuesAreAcceptedOnThePaperRobots) {
  for (const char* name : {"paper_3r", "pr_arm", "prismatic_4", "dual_arm"}) {
    const Scenario sc = load_scenario_arg(name);
    EXPECT_DOUBLE_EQ(sc.controller.rho, 5.0) << name;
    EXPECT_DOUBLE_EQ(sc.controller.rho_switch, 4.0) << name;
    EXPECT_DOUBLE_EQ(sc.controller.dtau_t, 0.05) << name;
    for (const Condition& c : failed(sc)) ADD_FAILURE() << name << ": " << c.key << ": " << c.rule << " " << c.detail;
  }
}

struct Broken {
  const char* name;
  std::vector<Override> sets;
  const char* key;       // reported key
  const char* rule_has;  // a piece of the rule that fails
  Severity severity;
  const char* id = "";     // the condition's id (control/conditions.hpp)
  const char* about = "";  // the part of the robot the refusal names
  // Another error that cannot hold while this one fails (q* on its limit
  // leaves no room to dwell either); "" for none.
  const char* also = "";
};

class BrokenAlone : public ::testing::TestWithParam<Broken> {};

// Exactly one condition fails, with its key and severity: the loader
// refuses an error (exit 2 in the front ends) and keeps a warning.
TEST_P(BrokenAlone, FailsAloneWithItsKeyAndSeverity) {
  const Broken& b = GetParam();
  std::vector<Override> sets = b.sets;
  Scenario sc;
  try {
    sc = load_scenario_arg("paper_3r", sets);
    ASSERT_EQ(b.severity, Severity::Warning) << b.name << ": the loader accepted an error";
    ASSERT_EQ(sc.warnings.size(), 1u) << b.name;
    EXPECT_NE(sc.warnings.front().find(std::string("key '") + b.key + "'"), std::string::npos) << sc.warnings.front();
    EXPECT_NE(sc.warnings.front().find(b.rule_has), std::string::npos) << sc.warnings.front();
  } catch (const InputError& e) {
    ASSERT_EQ(b.severity, Severity::Error) << b.name << ": refused a warning: " << e.what();
    EXPECT_EQ(e.key(), b.key) << e.what();
    EXPECT_NE(std::string(e.what()).find(b.rule_has), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::string(b.about) + ": "), std::string::npos) << e.what();
  }
  if (b.severity != Severity::Error) return;
  // The refusal's fixes: each, applied alone on top of the same sets, loads.
  const Scenario draft = load_scenario_arg("paper_3r", sets, LoadFor::Check);
  const ConditionInputs in = condition_inputs(draft);
  const Condition* failed_one = nullptr;
  std::vector<Condition> all = in.evaluate();
  for (const Condition& c : all) {
    if (c.ok || c.severity != Severity::Error || c.id == b.also) continue;
    EXPECT_EQ(failed_one, nullptr) << b.name << ": more than one error fails: " << c.id;
    failed_one = &c;
  }
  ASSERT_NE(failed_one, nullptr);
  EXPECT_EQ(failed_one->id, b.id);
  EXPECT_EQ(failed_one->about, b.about);
  const std::vector<Fix> fixes = suggest_fixes(in, *failed_one);
  EXPECT_FALSE(fixes.empty()) << b.name;
  for (const Fix& f : fixes) {
    std::vector<Override> with = sets;
    with.push_back({f.key, f.flag ? (f.to != 0.0 ? "true" : "false") : number_text(f.to)});
    if (*b.also == '\0') {
      EXPECT_NO_THROW((void)load_scenario_arg("paper_3r", with)) << b.name << ": " << fix_text(f, true);
    } else {
      for (const Condition& c : condition_inputs(load_scenario_arg("paper_3r", with, LoadFor::Check)).evaluate()) {
        EXPECT_TRUE(c.id != b.id || c.ok) << b.name << ": " << fix_text(f, true);
      }
    }
    // Strictly inside: the edge itself (from the other side) fails.
    EXPECT_TRUE(f.flag || f.to != f.from) << f.key;
    // Rounded inward to 3 significant digits: the rule's edge is far from
    // every other rule's in these cases.
    if (!f.flag) {
      char three[32];
      std::snprintf(three, sizeof three, "%.3g", f.to);
      EXPECT_EQ(std::strtod(three, nullptr), f.to) << b.name << ": " << fix_text(f, true) << " has more digits";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BrokenAlone,
    ::testing::Values(
        Broken{"rho_order",
               {{"controller.rho_switch", "5.0"}},
               "controller.rho_switch",
               "rho' < rho",
               Severity::Error,
               "rho_order",
               "the thresholds"},
        Broken{"rho_order_named",
               {{"controller.rho", "3.9"}},
               "controller.rho",
               "rho' < rho",
               Severity::Error,
               "rho_order",
               "the thresholds"},
        Broken{"eps_e_order",
               {{"controller.eps_e", "0.2"}},
               "controller.eps_e",
               "eps^e < eps^e'",
               Severity::Error,
               "eps_e_order",
               "the thresholds"},
        Broken{"eps_m_order",
               {{"controller.eps_m", "0.2"}},
               "controller.eps_m",
               "eps^m < eps^m'",
               Severity::Error,
               "eps_m_order",
               "the thresholds"},
        Broken{"dtau_dt",
               {{"sim.dt", "0.06"}, {"controller.predictive_switch", "false"}},
               "sim.dt",
               "dtau^t >= dt",
               Severity::Error,
               "dtau_dt",
               "the transition"},
        Broken{"dtau_10s",
               // Slow joints: the e law's ramp in t's second half (3 s)
               // would reach the limits otherwise.
               {{"controller.dtau_t", "6"},
                {"sim.duration", "100"},
                {"controller.predictive_switch", "false"},
                {"controller.u_q_max", "0.01"}},
               "controller.dtau_t",
               "at most 10 s",
               Severity::Error,
               "dtau_max",
               "the transition"},
        Broken{"dtau_run",
               {{"sim.duration", "0.09"}},
               "sim.duration",
               "fits in the run",
               Severity::Error,
               "dtau_run",
               "the transition"},
        Broken{"q_star_singular",
               {{"joints.2.q_star", "0.0"}, {"joints.3.q_star", "0.0"}},
               "joints.3.q_star",
               "||J^+(q*)|| < rho'",
               Severity::Error,
               "q_star_jpinv",
               "q*"},
        Broken{"q_star_limit",
               {{"joints.2.q_star", "2.0"}},
               "joints.2.q_star",
               "d(q*, F^c) > eps^e'",
               Severity::Error,
               "q_star_limits",
               "joint 2 (revolute, joints.2)",
               "dwell_distance"},
        // The ball about q* clears eps^e' by less than the e-law travel:
        // d(q*) = 0.25, 0.25 - 0.05 - 0.026 * 2 = 0.148 <= 0.15.
        Broken{"dwell_d",
               {{"joints.2.min", "1.25"}},
               "joints.2.min",
               "dwell time in e",
               Severity::Error,
               "dwell_distance",
               "joint 2 (revolute, joints.2)"},
        // 0.594 - 0.05 - 0.026 * 20 = 0.024 <= 0.15.
        Broken{"dwell_d_speed",
               {{"controller.u_q_max", "20.0"}},
               "controller.u_q_max",
               "dwell time in e",
               Severity::Error,
               "dwell_distance",
               "joint 2 (revolute, joints.2)"},
        Broken{"delta_p", {{"controller.delta_p", "5"}}, "controller.delta_p", "p exit reachable", Severity::Warning},
        Broken{"q0_eps",
               {{"joints.2.q0", "2.06"}},
               "joints.2.q0",
               "(11) holds from t = 0",
               Severity::Error,
               "q0_eps_e",
               "joint 2 (revolute, joints.2)"},
        // The predicted distance rule ends e at d = eps^e + dtau^t U = 0.45,
        // q*'s distance on both sides: an e interval of 7 ms ran before
        // it was an error (docs/controller.md, "Dwell time in e").
        Broken{"dwell_predicted",
               {{"joints.2.min", "1.05"}, {"joints.2.max", "1.95"}, {"controller.dtau_t", "0.2"}},
               "controller.dtau_t",
               "max(eps^e', eps^e + dtau^t U_i)",
               Severity::Error,
               "dwell_distance",
               "joint 2 (revolute, joints.2)"}),
    [](const ::testing::TestParamInfo<Broken>& i) { return std::string(i.param.name); });

// Each limit plane travels at its own joint's bound: a fast q1, which has
// no limit, does not shorten the dwell time; a fast q2 does.
TEST(Conditions, DwellRuleUsesEachLimitsOwnSpeedBound) {
  Scenario sc = load_scenario_arg("paper_3r");
  sc.controller.u_q_max[0] = 50.0;  // q1 has no limit: no plane to travel to
  for (const Condition& c : failed(sc)) {
    EXPECT_EQ(c.rule.find("min over limits"), std::string::npos) << c.rule << " " << c.detail;
  }
  sc.controller.u_q_max[1] = 50.0;  // q2 is 0.594 from its limit
  bool dwell = false;
  for (const Condition& c : failed(sc)) dwell = dwell || c.rule.find("min over limits") != std::string::npos;
  EXPECT_TRUE(dwell);
}

TEST(Conditions, SigmaDwellIsAWarningNamingLJ) {
  Scenario sc = load_scenario_arg("paper_3r");
  sc.controller.delta_m_switch = 0.2;  // d(q*) - 0.2 - 0.052 > 0.15 still; the sigma ball is not
  const std::vector<Condition> f = failed(sc);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.front().severity, Severity::Warning);
  EXPECT_NE(f.front().detail.find("L_J"), std::string::npos);
}

TEST(Conditions, QStarWithFZeroIsRefusedForP) {
  // Three equal links turned by 2 pi / 3 each close a triangle: the EE is
  // on the first joint (f(q*) = 0), so align is 0 at every heading and p
  // could never hand back to m.
  Scenario sc = load_scenario_arg("paper_3r");
  for (int i : {1, 2}) {
    sc.robot.joints[i].min = -2.6;
    sc.robot.joints[i].max = 2.6;
  }
  sc.controller.q_star << 0.8, 2.0 * std::numbers::pi / 3, 2.0 * std::numbers::pi / 3;
  bool f_rule = false;
  for (const Condition& c : failed(sc)) {
    if (c.rule.find("||f(q*)|| > eps^m'") == std::string::npos) continue;
    f_rule = true;
    EXPECT_EQ(c.key, "joints.q_star");
    EXPECT_EQ(c.severity, Severity::Error);
  }
  EXPECT_TRUE(f_rule);
}

// L_J is a true Lipschitz constant of sigma_min: no pair of configurations
// in the joints' ranges changes sigma_min by more than L_J ||q - q'||; on
// robots with prismatic joints too, where reach alone underestimates it.
TEST(Conditions, LipschitzConstantBoundsSigmaMin) {
  for (const char* name : {"paper_3r", "pr_arm", "prismatic_4", "dual_arm", "linear_limits"}) {
    const Scenario sc = load_scenario_arg(name);
    const Robot& r = sc.robot;
    const double lip = sigma_min_lipschitz(r);
    ASSERT_TRUE(std::isfinite(lip)) << name;
    std::mt19937_64 rng(7);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      State a = sc.initial, b = sc.initial;
      for (int i = 0; i < r.n; ++i) {
        const Joint& j = r.joints[i];
        const double lo = j.has_min() ? j.min : -3.14, hi = j.has_max() ? j.max : 3.14;
        a.q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
        b.q[i] = a.q[i] + std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
      }
      Kinematics ka, kb;
      compute_kinematics(r, a, ka);
      compute_kinematics(r, b, kb);
      const double dq = (a.q - b.q).norm();
      const double ds = std::abs(std::sqrt(ka.sigma_min_sq) - std::sqrt(kb.sigma_min_sq));
      worst = std::max(worst, ds / dq);
    }
    EXPECT_LE(worst, lip) << name;
    EXPECT_GT(worst, 0.1 * lip) << name << ": L_J = " << lip << " is far above the steepest slope " << worst;
    std::cout << "  " << name << ": L_J " << lip << ", steepest sampled slope " << worst << "\n";
  }
}

// A prismatic joint after a revolute one (not joint 1): its column turns
// 1 rad per rad of that joint, whatever the reach, so a robot shrunk to a
// tiny reach still gets L_J >= 1 from that term.
TEST(Conditions, LipschitzConstantCountsPrismaticColumnsAtOnePerRadian) {
  Scenario sc = load_scenario_arg("prismatic_4");
  Robot r = sc.robot;
  for (int i = 0; i < r.n; ++i) {
    r.joints[i].length *= 1e-3;
    if (r.joints[i].type == JointType::Prismatic) {
      r.joints[i].min *= 1e-3;
      r.joints[i].max *= 1e-3;
    }
  }
  EXPECT_GE(sigma_min_lipschitz(r), 1.0);
}

// The conditions the loader cannot reach alone (its readers refuse a
// delta^m' <= 0 and a q0 outside the limits first, each naming its key),
// and the platform-assist one, broken on the inputs directly: exactly it
// fails, about the right part, and each fix passes it.
void expect_fails_alone(const ConditionInputs& in, const std::string& id, const std::string& about) {
  const Condition* failed_one = nullptr;
  const std::vector<Condition> all = in.evaluate();
  for (const Condition& c : all) {
    if (c.ok || c.severity != Severity::Error) continue;
    EXPECT_EQ(c.id, id) << "another error fails: " << c.id;
    failed_one = &c;
  }
  ASSERT_NE(failed_one, nullptr) << id;
  EXPECT_EQ(failed_one->about, about);
  const std::vector<Fix> fixes = suggest_fixes(in, *failed_one);
  EXPECT_FALSE(fixes.empty()) << id;
  for (const Fix& f : fixes) {
    ConditionInputs t = in;
    ASSERT_TRUE(set_key_value(t, f.key, f.to)) << f.key;
    EXPECT_TRUE(errors_pass(t.evaluate())) << id << ": " << fix_text(f, true);
  }
}

TEST(Conditions, DeltaMAtZeroFailsAloneAndItsFixPasses) {
  ConditionInputs in = condition_inputs(load_scenario_arg("paper_3r"));
  in.params.delta_m_switch = 0.0;
  expect_fails_alone(in, "delta_m_positive", "the thresholds");
}

TEST(Conditions, AStartOutsideTheLimitsFailsAloneAndItsFixPasses) {
  ConditionInputs in = condition_inputs(load_scenario_arg("paper_3r"));
  in.initial.q[1] = in.robot.joints[1].max + 0.01;
  in.params.eps_e = 1e-3;  // so that only "q0 in F" fails, not (11) at t = 0 too
  in.params.eps_e_switch = 0.15;
  const std::vector<Condition> all = in.evaluate();
  int errors = 0;
  for (const Condition& c : all) errors += !c.ok && c.severity == Severity::Error && c.id != "q0_eps_e";
  EXPECT_EQ(errors, 1);
  for (const Condition& c : all) {
    if (c.id == "q0_inside") {
      EXPECT_FALSE(c.ok);
      EXPECT_EQ(c.about, "joint 2 (revolute, joints.2)");
      for (const Fix& f : suggest_fixes(in, c)) {
        ConditionInputs t = in;
        set_key_value(t, f.key, f.to);
        for (const Condition& again : t.evaluate()) {
          EXPECT_TRUE(again.id != "q0_inside" || again.ok) << fix_text(f, true);
        }
      }
    }
  }
}

TEST(Conditions, AnAssistPointOnTheAxleFailsAloneAndItsFixPasses) {
  // Turn q1* until the EE at q* lies across the heading (|align| small).
  ConditionInputs in = condition_inputs(load_scenario_arg("paper_3r"));
  in.params.platform_assist = true;
  bool found = false;
  for (double q1 = -3.1; q1 < 3.1 && !found; q1 += 0.01) {
    in.params.q_star[0] = q1;
    const std::vector<Condition> all = in.evaluate();
    int failing = 0;
    bool assist = false;
    for (const Condition& c : all) {
      if (c.ok || c.severity != Severity::Error) continue;
      ++failing;
      assist = assist || c.id == "assist_align";
    }
    found = assist && failing == 1;
  }
  ASSERT_TRUE(found) << "no q1* puts the EE on the axle line";
  expect_fails_alone(in, "assist_align", "q*");
}

// Every condition has a test above that breaks it alone: a new one fails
// here until it gets one.
TEST(Conditions, EveryConditionHasATestThatBreaksIt) {
  const std::set<std::string> covered = {"rho_order",      "eps_e_order", "eps_m_order",   "delta_m_positive",
                                         "dtau_dt",        "dtau_max",    "dtau_run",      "q_star_jpinv",
                                         "q_star_limits",  "q_star_f",    "delta_p_reach", "assist_align",
                                         "dwell_distance", "dwell_sigma", "q0_inside",     "q0_eps_e"};
  ConditionInputs in = condition_inputs(load_scenario_arg("paper_3r"));
  in.params.platform_assist = true;  // its condition is listed only then
  for (const Condition& c : in.evaluate()) EXPECT_TRUE(covered.count(c.id)) << c.id << " has no test";
}

}  // namespace
}  // namespace mm

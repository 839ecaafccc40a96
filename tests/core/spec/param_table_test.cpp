// The parameter table (src/core/spec/param_table.hpp) drives the reader,
// the writer, --set and the panel's value rules: each row is checked
// through those, not against a copy of the table.
#include "core/spec/param_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/io/scenario_writer.hpp"

namespace mm {
namespace {

// A value for a Number row that no default has: 1.5 times the default.
std::string scaled(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", 1.5 * v);
  return buf;
}

TEST(ParamTable, KeysAreUniqueAndFoundByName) {
  std::set<std::string> keys;
  for (const ParamInfo& p : param_table()) {
    EXPECT_TRUE(keys.insert(p.key()).second) << p.key();
    EXPECT_EQ(find_param(p.key()), &p) << p.key();
    EXPECT_FALSE(p.meaning.empty()) << p.key();
    EXPECT_FALSE(p.label.empty()) << p.key();
  }
  EXPECT_EQ(find_param("controller.rho_switc"), nullptr);
  EXPECT_EQ(find_param("sim.rho_switch"), nullptr);
  EXPECT_EQ(find_param("controller"), nullptr);
}

// Each Number row, set by --set, reaches its member; saved and loaded
// again, it keeps its value. A row wired to the wrong member, or missing
// from the reader or the writer, fails here.
TEST(ParamTable, EveryNumberRowIsReadByTheLoaderAndWrittenBySave) {
  const Scenario base = load_scenario_arg("paper_3r", {});
  for (const ParamInfo& p : param_table()) {
    if (p.type != ParamType::Number) continue;
    const double before = p.value(base.controller, base.sim);
    Scenario s;
    try {
      s = load_scenario_arg("paper_3r", {{p.key(), scaled(before)}});
    } catch (const InputError& e) {
      // A few values break an ordering rule at 1.5x (rho' above rho): then
      // the message must name this key.
      EXPECT_NE(std::string(e.what()).find(p.key()), std::string::npos) << e.what();
      continue;
    }
    EXPECT_DOUBLE_EQ(p.value(s.controller, s.sim), 1.5 * before) << p.key();
    // No other row moved.
    for (const ParamInfo& q : param_table()) {
      if (&q != &p && q.type == ParamType::Number) {
        EXPECT_DOUBLE_EQ(q.value(s.controller, s.sim), q.value(base.controller, base.sim))
            << p.key() << " moved " << q.key();
      }
    }
    const Scenario again = load_scenario_text(scenario_to_toml(s), "<saved>", {});
    EXPECT_DOUBLE_EQ(p.value(again.controller, again.sim), 1.5 * before) << p.key();
  }
}

TEST(ParamTable, EveryFlagRowIsReadAndWritten) {
  const Scenario base = load_scenario_arg("paper_3r", {});
  int flags = 0;
  for (const ParamInfo& p : param_table()) {
    if (p.type != ParamType::Flag) continue;
    ++flags;
    const bool before = base.controller.*p.controller_flag;
    const Scenario s = load_scenario_arg("paper_3r", {{p.key(), before ? "false" : "true"}});
    EXPECT_EQ(s.controller.*p.controller_flag, !before) << p.key();
    const Scenario again = load_scenario_text(scenario_to_toml(s), "<saved>", {});
    EXPECT_EQ(again.controller.*p.controller_flag, !before) << p.key();
  }
  EXPECT_EQ(flags, 2);
}

TEST(ParamTable, EveryNumberRowRefusesZeroAtLoadNamingItsKey) {
  for (const ParamInfo& p : param_table()) {
    if (p.type == ParamType::Flag) continue;
    try {
      (void)load_scenario_arg("paper_3r", {{p.key(), "0"}});
      ADD_FAILURE() << p.key() << " = 0 was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + p.key() + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(kParamNumberRule), std::string::npos) << what;
    }
  }
}

TEST(ParamTable, LiveValuesAreCheckedByTheLoadersRule) {
  ControllerParams c = load_scenario_arg("paper_3r", {}).controller;
  EXPECT_TRUE(check_param_values(c, 3).empty());
  c.k_e = -1.0;
  c.u_q_max[1] = 0.0;
  c.dtau_t = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Condition> bad = check_param_values(c, 3);
  std::set<std::string> keys;
  for (const Condition& b : bad) {
    EXPECT_FALSE(b.ok);
    EXPECT_EQ(b.severity, Severity::Error);
    EXPECT_EQ(b.rule, kParamNumberRule);
    keys.insert(b.key);
  }
  EXPECT_EQ(keys, (std::set<std::string>{"controller.k_e", "controller.u_q_max.2", "controller.dtau_t"}));
}

TEST(ParamTable, UnknownControllerKeysAreRefusedWithTheClosestRow) {
  try {
    (void)load_scenario_arg("paper_3r", {{"controller.k_asist", "0.3"}});
    FAIL() << "a misspelt key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k_assist"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mm

// What would make a failed load-time condition (control/conditions.hpp)
// pass: for each key the rule reads, the value that passes with every other
// key unchanged, found by search on the conditions themselves, so it holds
// for every rule, now and added later (docs/scenarios.md, "Your own robot").
// The loader words them into its refusal, `mmsim-headless check` lists
// them, and `check --fix` applies the smallest.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

// Everything check_conditions reads.
struct ConditionInputs {
  Robot robot;
  ControllerParams params;
  State initial;
  SimParams sim;
  std::vector<Condition> evaluate() const;
};
ConditionInputs condition_inputs(const Scenario& s);
// One robot of a run, on the run's clock.
ConditionInputs condition_inputs(const RobotSpec& robot, const SimParams& sim);

// A numeric or true/false key's value in `in` ("controller.rho_switch",
// "controller.u_q_max" when every joint has the same, "joints.2.max",
// "joints.1.q_star", "joints.3.q0", "sim.dt"); nullopt for a key this
// cannot read (constraints, a per-joint rate that differs).
std::optional<double> key_value(const ConditionInputs& in, const std::string& key);
// `in` with key set to value; false (in unchanged) for a key key_value
// cannot read.
bool set_key_value(ConditionInputs& in, const std::string& key, double value);

// The keys a condition's rule reads, each a single value: its key and
// related keys, "joints.q_star" spread over the joints.
std::vector<std::string> condition_keys(const Condition& c, const ConditionInputs& in);

// For the failed condition `failed` of in.evaluate(): one Fix per key that
// can make it pass alone, without making another error fail, each value
// rounded inward to 3 significant digits (more when 3 would not pass).
// Keys with no such value are left out.
std::vector<Fix> suggest_fixes(const ConditionInputs& in, const Condition& failed);

// The refusal's words for people, after its rule and numbers: "joint 2
// (prismatic, joints.2): MEANING Any one of these passes:
// controller.eps_e_switch <= 0.197, controller.delta_m_switch <= 0.047
// (default 0.05), joints.2.max >= 0.803." written(key): whether the user
// gave the key (else its value is marked as the default in force); prefix
// goes before each key ("robots.0." in a cooperative file).
std::string condition_advice(const Condition& c, const std::vector<Fix>& fixes,
                             const std::function<bool(const std::string&)>& written, const std::string& prefix = "");
// The value a fix sets, as --set takes it: "0.047", "false".
std::string fix_value_text(const Fix& f);
// "controller.delta_m_switch <= 0.047 (default 0.05)", as above.
std::string fix_text(const Fix& f, bool written, const std::string& prefix = "");

// Whether every error condition passes.
bool errors_pass(const std::vector<Condition>& conditions);

// The nearest accepted inputs (check --fix): only controller keys and q*
// change, never the geometry, the limits, q0 or [sim]; as few keys as it
// can, each by the smallest relative amount among the fixes that pass,
// plus a safety margin of 1% of the change, rounded inward.
struct FixPlan {
  bool fixed = false;          // every error passes with `changes` applied
  std::vector<Fix> changes;    // in the order applied
  std::vector<Fix> elsewhere;  // not fixed: the other changes that would pass a remaining error
  ConditionInputs result;      // in with `changes` applied
};
// keep: keys the plan must not change (a refused edit's own key: the fix
// keeps what the user asked for and changes the rest).
FixPlan plan_fix(const ConditionInputs& in, const std::vector<std::string>& keep = {});
// Whether plan_fix may change key: controller keys and joints.N.q_star.
bool fixable_key(const std::string& key);

}  // namespace mm

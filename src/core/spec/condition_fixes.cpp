#include "core/spec/condition_fixes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/spec/param_table.hpp"
#include "core/util/number_text.hpp"

namespace mm {

std::vector<Condition> ConditionInputs::evaluate() const {
  return check_conditions(robot, params, initial, sim.dt, sim.duration);
}

ConditionInputs condition_inputs(const Scenario& s) { return condition_inputs(s, s.sim); }
ConditionInputs condition_inputs(const RobotSpec& robot, const SimParams& sim) {
  return {robot.robot, robot.controller, robot.initial, sim};
}

std::string fix_value_text(const Fix& f) {
  return f.flag ? std::string(f.to != 0.0 ? "true" : "false") : number_text(f.to);
}

namespace {

// "joints.3.max" -> {2, "max"} (joint 3, 0-based); nullopt for anything else.
struct JointKey {
  int joint;
  std::string field;
};
std::optional<JointKey> parse_joint_key(const std::string& key, int n) {
  const std::string prefix = "joints.";
  if (key.rfind(prefix, 0) != 0) return std::nullopt;
  const std::size_t dot = key.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size()) return std::nullopt;
  const std::string index = key.substr(prefix.size(), dot - prefix.size());
  if (index.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int i = std::atoi(index.c_str()) - 1;  // keys count joints from 1 (core/model/robot.hpp)
  if (i < 0 || i >= n) return std::nullopt;
  return JointKey{i, key.substr(dot + 1)};
}

// Keys whose value must stay > 0 (the parameter table's number rule).
bool must_be_positive(const std::string& key) { return key.rfind("controller.", 0) == 0 || key.rfind("sim.", 0) == 0; }

bool is_flag(const std::string& key) {
  const ParamInfo* p = find_param(key);
  return p != nullptr && p->type == ParamType::Flag;
}

const Condition* find_id(const std::vector<Condition>& all, const std::string& id) {
  for (const Condition& c : all) {
    if (c.id == id) return &c;
  }
  return nullptr;
}
// The result points into `all`: never into a temporary.
const Condition* find_id(std::vector<Condition>&& all, const std::string& id) = delete;

// The ids of the failed errors.
std::vector<std::string> failed_errors(const std::vector<Condition>& all) {
  std::vector<std::string> out;
  for (const Condition& c : all) {
    if (!c.ok && c.severity == Severity::Error) out.push_back(c.id);
  }
  return out;
}

// v rounded to `digits` significant digits, away from `from` (so inward,
// when v is the first passing value beyond the rule's edge).
double round_away(double v, double from, int digits) {
  if (v == 0.0) return v;
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(v))) - (digits - 1));
  const double q = v / unit;
  const double r = (v > from ? std::ceil(q - 1e-9) : std::floor(q + 1e-9)) * unit;
  // Through its decimal text, so the value is the one the message shows.
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, r);
  return std::strtod(text, nullptr);
}

}  // namespace

std::optional<double> key_value(const ConditionInputs& in, const std::string& key) {
  if (const ParamInfo* p = find_param(key)) {
    switch (p->type) {
      case ParamType::Number:
        return p->value(in.params, in.sim);
      case ParamType::Flag:
        return in.params.*p->controller_flag ? 1.0 : 0.0;
      case ParamType::JointNumbers: {
        const VecQ& v = in.params.*p->joint_numbers;
        if (v.size() == 0 || v.maxCoeff() != v.minCoeff()) return std::nullopt;
        return v[0];
      }
    }
  }
  const std::optional<JointKey> j = parse_joint_key(key, in.robot.n);
  if (!j) return std::nullopt;
  const Joint& joint = in.robot.joints[j->joint];
  if (j->field == "min" && joint.has_min()) return joint.min;
  if (j->field == "max" && joint.has_max()) return joint.max;
  if (j->field == "q_star") return in.params.q_star[j->joint];
  if (j->field == "q0") return in.initial.q[j->joint];
  if (j->field == "u_q_max") return in.params.u_q_max[j->joint];
  return std::nullopt;
}

bool set_key_value(ConditionInputs& in, const std::string& key, double value) {
  if (!key_value(in, key)) return false;
  if (const ParamInfo* p = find_param(key)) {
    switch (p->type) {
      case ParamType::Number:
        (p->controller_number ? in.params.*p->controller_number : in.sim.*p->sim_number) = value;
        return true;
      case ParamType::Flag:
        in.params.*p->controller_flag = value != 0.0;
        return true;
      case ParamType::JointNumbers:
        (in.params.*p->joint_numbers).setConstant(value);
        return true;
    }
  }
  const JointKey j = *parse_joint_key(key, in.robot.n);
  Joint& joint = in.robot.joints[j.joint];
  if (j.field == "min") joint.min = value;
  if (j.field == "max") joint.max = value;
  if (j.field == "q_star") in.params.q_star[j.joint] = value;
  if (j.field == "q0") in.initial.q[j.joint] = value;
  if (j.field == "u_q_max") in.params.u_q_max[j.joint] = value;
  return true;
}

std::vector<std::string> condition_keys(const Condition& c, const ConditionInputs& in) {
  std::vector<std::string> keys;
  const auto add = [&](const std::string& k) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end() && key_value(in, k)) keys.push_back(k);
  };
  std::vector<std::string> all = {c.key};
  all.insert(all.end(), c.related.begin(), c.related.end());
  for (const std::string& k : all) {
    if (k == "joints.q_star" || k == "joints.q0") {
      for (int i = 0; i < in.robot.n; ++i) add(joint_key(i) + k.substr(6));
    } else {
      add(k);
    }
  }
  return keys;
}

std::string fix_text(const Fix& f, bool written, const std::string& prefix) {
  const auto value = [&](double v) { return f.flag ? std::string(v != 0.0 ? "true" : "false") : number_text(v); };
  // [sim] is shared by every robot: never under a robot prefix.
  std::string out = (f.key.rfind("sim.", 0) == 0 ? std::string() : prefix) + f.key +
                    (f.flag          ? " = "
                     : f.to > f.from ? " >= "
                                     : " <= ") +
                    value(f.to);
  if (!written) out += " (default " + value(f.from) + ")";
  return out;
}

std::string condition_advice(const Condition& c, const std::vector<Fix>& fixes,
                             const std::function<bool(const std::string&)>& written, const std::string& prefix) {
  std::string out = c.about.empty() ? c.meaning : c.about + ": " + c.meaning;
  if (fixes.empty()) return out + " No one key of the controller, q* or the limits fixes it alone.";
  out += " Any one of these passes: ";
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    out += (i ? ", " : "") + fix_text(fixes[i], written(fixes[i].key), prefix);
  }
  return out + ".";
}

bool errors_pass(const std::vector<Condition>& conditions) { return failed_errors(conditions).empty(); }

std::vector<Fix> suggest_fixes(const ConditionInputs& in, const Condition& failed) {
  const std::vector<std::string> before = failed_errors(in.evaluate());
  // Passes: the rule holds, and no error fails that passed before.
  const auto passes = [&](const std::string& key, double v, bool others_too) {
    ConditionInputs t = in;
    set_key_value(t, key, v);
    const std::vector<Condition> all = t.evaluate();
    const Condition* c = find_id(all, failed.id);
    if (c != nullptr && !c->ok) return false;
    if (!others_too) return true;
    // The table's value rules too (every number > 0, a run of at most
    // kMaxSteps steps), as the loader applies them.
    if (!check_sim_values(t.sim).empty() || !check_param_values(t.params, t.robot.n).empty()) return false;
    for (const std::string& id : failed_errors(all)) {
      if (id != failed.id && std::find(before.begin(), before.end(), id) == before.end()) return false;
    }
    return true;
  };
  std::vector<Fix> fixes;
  for (const std::string& key : condition_keys(failed, in)) {
    const double from = *key_value(in, key);
    if (is_flag(key)) {
      if (passes(key, from != 0.0 ? 0.0 : 1.0, true)) fixes.push_back({key, from, from != 0.0 ? 0.0 : 1.0, true});
      continue;
    }
    std::optional<double> best;
    const double scale = std::abs(from) > 1e-6 ? std::abs(from) : 1.0;
    for (const double dir : {1.0, -1.0}) {
      // The nearest passing value in this direction: grow the step until
      // one passes, then bisect back to the rule's edge.
      // A key that must stay > 0 goes down by halvings once a step would
      // reach 0.
      std::vector<double> steps;
      for (int k = -16; k <= 8; ++k) steps.push_back(from + dir * scale * std::ldexp(1.0, k));
      if (must_be_positive(key) && dir < 0) {
        steps.erase(std::remove_if(steps.begin(), steps.end(), [](double v) { return v <= 0.0; }), steps.end());
        for (int j = 2; j <= 40; ++j) steps.push_back(from * std::ldexp(1.0, -j));
      }
      double fail = from, pass = NAN;
      for (const double v : steps) {
        if (passes(key, v, false)) {
          pass = v;
          break;
        }
        fail = v;
      }
      if (std::isnan(pass)) continue;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (fail + pass);
        (passes(key, mid, false) ? pass : fail) = mid;
      }
      // Rounded inward to 3 digits, or one unit of the last digit further
      // in (a strict rule's edge on the grid); more digits where that
      // would overshoot into another rule.
      std::optional<double> chosen;
      for (int digits = 3; digits <= 8 && !chosen; ++digits) {
        const double r = round_away(pass, from, digits);
        if (passes(key, r, true)) {
          chosen = r;
        } else {
          const double unit = std::pow(10.0, std::floor(std::log10(std::abs(r))) - (digits - 1));
          const double next = round_away(r + dir * 0.5 * unit, from, digits);
          if (passes(key, next, true)) chosen = next;
        }
      }
      if (!chosen && passes(key, pass, true)) chosen = pass;
      if (chosen && (!best || std::abs(*chosen - from) < std::abs(*best - from))) best = chosen;
    }
    if (best) fixes.push_back({key, from, *best, false});
  }
  return fixes;
}

bool fixable_key(const std::string& key) {
  if (key.rfind("controller.", 0) == 0) return true;
  const std::string tail = ".q_star";
  return key.rfind("joints.", 0) == 0 && key.size() > tail.size() &&
         key.compare(key.size() - tail.size(), tail.size(), tail) == 0;
}

namespace {

// When no one key fixes a failed error alone (both ends of a joint's range
// tight about q*, say), the step that widens its margin the most per unit
// of relative change, a quarter of the way at a time, without failing
// another error; the next round may then fix it with one key.
std::optional<Fix> partial_step(const ConditionInputs& in, const std::vector<Condition>& all,
                                const std::vector<std::string>& keep) {
  const std::vector<std::string> before = failed_errors(all);
  std::optional<Fix> best;
  double best_gain = 0.0;
  for (const Condition& c : all) {
    if (c.ok || c.severity != Severity::Error || std::isnan(c.margin)) continue;
    for (const std::string& key : condition_keys(c, in)) {
      if (!fixable_key(key) || std::find(keep.begin(), keep.end(), key) != keep.end()) continue;
      const double from = *key_value(in, key);
      std::vector<std::pair<double, double>> tries;  // value, relative change
      if (is_flag(key)) {
        tries.push_back({from != 0.0 ? 0.0 : 1.0, 1.0});
      } else {
        const double scale = std::abs(from) > 1e-6 ? std::abs(from) : 1.0;
        for (const double r : {0.25, -0.25}) tries.push_back({round_away(from + r * scale, from, 3), std::abs(r)});
      }
      for (const auto& [v, rel] : tries) {
        if (must_be_positive(key) && v <= 0.0) continue;
        ConditionInputs t = in;
        set_key_value(t, key, v);
        const std::vector<Condition> after = t.evaluate();
        const Condition* now = find_id(after, c.id);
        if (now == nullptr || std::isnan(now->margin)) continue;
        bool worse = !check_sim_values(t.sim).empty() || !check_param_values(t.params, t.robot.n).empty();
        for (const std::string& id : failed_errors(after)) {
          worse = worse || std::find(before.begin(), before.end(), id) == before.end();
        }
        const double gain = (now->margin - c.margin) / rel;
        if (!worse && gain > best_gain) {
          best_gain = gain;
          best = Fix{key, from, v, is_flag(key)};
        }
      }
    }
  }
  return best;
}

}  // namespace

FixPlan plan_fix(const ConditionInputs& in, const std::vector<std::string>& keep) {
  FixPlan plan;
  plan.result = in;
  // One key at a time, the smallest relative change first, preferring the
  // change that leaves the fewest errors; at most one change per error.
  for (std::size_t round = 0; round < 16; ++round) {
    const std::vector<Condition> all = plan.result.evaluate();
    if (errors_pass(all)) {
      plan.fixed = true;
      return plan;
    }
    std::optional<Fix> best;
    std::size_t best_left = 0;
    double best_rel = 0.0;
    for (const Condition& c : all) {
      if (c.ok || c.severity != Severity::Error) continue;
      for (Fix f : suggest_fixes(plan.result, c)) {
        if (!fixable_key(f.key) || std::find(keep.begin(), keep.end(), f.key) != keep.end()) continue;
        if (!f.flag) {
          // The safety margin, then 3 digits inward; kept only if it passes.
          const double wider = round_away(f.to + 0.01 * (f.to - f.from), f.from, 3);
          ConditionInputs t = plan.result;
          set_key_value(t, f.key, wider);
          const std::vector<Condition> after = t.evaluate();  // find_id points into it
          const Condition* again = find_id(after, c.id);
          if (again == nullptr || again->ok) f.to = wider;
        }
        ConditionInputs t = plan.result;
        set_key_value(t, f.key, f.to);
        const std::size_t left = failed_errors(t.evaluate()).size();
        const double rel = f.flag ? 1.0 : std::abs(f.to - f.from) / std::max(std::abs(f.from), 1e-9);
        if (!best || left < best_left || (left == best_left && rel < best_rel)) {
          best = f;
          best_left = left;
          best_rel = rel;
        }
      }
    }
    if (!best) best = partial_step(plan.result, all, keep);
    if (!best) break;
    set_key_value(plan.result, best->key, best->to);
    plan.changes.push_back(*best);
  }
  plan.fixed = errors_pass(plan.result.evaluate());
  if (plan.fixed) return plan;
  for (const Condition& c : plan.result.evaluate()) {
    if (c.ok || c.severity != Severity::Error) continue;
    for (const Fix& f : suggest_fixes(plan.result, c)) {
      if (!fixable_key(f.key)) plan.elsewhere.push_back(f);
    }
  }
  return plan;
}

}  // namespace mm

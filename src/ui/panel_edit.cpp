#include "ui/panel_edit.hpp"

#include "core/spec/condition_fixes.hpp"
#include "core/spec/param_table.hpp"
#include "core/util/number_text.hpp"

namespace mm::ui {

std::vector<Condition> check_joint_limits(const Robot& robot) {
  std::vector<Condition> out;
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (!j.has_min() || !j.has_max() || j.min < j.max) continue;
    Condition bad;
    bad.key = joint_key(i) + ".min";
    bad.related = {joint_key(i) + ".max"};
    bad.rule = "min must be < max";
    bad.detail = "min = " + number_text(j.min) + ", max = " + number_text(j.max);
    bad.ok = false;
    out.push_back(std::move(bad));
  }
  return out;
}

bool accept_edit(const Run& run, PanelModel& m, const std::string& key, const std::string& shown) {
  if (m.recording && !(m.draft_sim == run.spec().sim)) {
    // The frames so far and their frames.json have the old step.
    m.rejected_key = key;
    m.rejected_message = key + " = " + shown + " not applied: a new [sim] restarts the run; stop recording first";
    sync_drafts(run, m);
    return false;
  }
  validate_drafts(run, m);
  if (m.draft_valid) {
    m.rejected_key.clear();
    m.rejected_message.clear();
    m.fix_offered = false;
    return true;
  }
  const Condition* broken = nullptr;
  for (const Condition& c : m.conditions) {
    if (!c.ok && c.severity == Severity::Error && !c.about_q0) {
      broken = &c;
      break;
    }
  }
  m.rejected_key = key;
  m.rejected_message = key + " = " + shown + " not applied: " + (broken ? broken->rule : std::string("a rule failed"));
  if (broken && !broken->detail.empty()) m.rejected_message += " (" + broken->detail + ")";
  // What it means and what would pass, as the loader words it; and the
  // nearest set that passes, offered as a button under the field.
  m.fix_offered = false;
  if (broken && !broken->id.empty()) {
    const ConditionInputs in{m.draft_robot, m.draft, run.robot(m.robot).state(), m.draft_sim};
    m.rejected_message +=
        ". " + condition_advice(*broken, suggest_fixes(in, *broken), [](const std::string&) { return true; });
    const FixPlan plan = plan_fix(in, {key});  // keeps the value the user asked for
    if (plan.fixed && !plan.changes.empty()) {
      m.fix_offered = true;
      m.fix_params = plan.result.params;
      m.fix_robot = m.draft_robot;  // the user's limits, as refused
      m.fix_text.clear();
      for (const Fix& f : plan.changes) {
        m.fix_text += (m.fix_text.empty() ? "" : ", ") + f.key + " = " + fix_value_text(f);
      }
    }
  }
  // Back to what runs, and its conditions.
  sync_drafts(run, m);
  return false;
}

}  // namespace mm::ui

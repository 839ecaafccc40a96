#include "app/panel_actions.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "app/scenario_file.hpp"
#include "core/io/run_loader.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/util/number_text.hpp"

namespace mm::app {

namespace {

// The draft's joint limits differ from the running robot's.
bool limits_edited(const Robot& running, const Robot& draft) {
  for (int i = 0; i < running.n; ++i) {
    if (running.joints[i].min != draft.joints[i].min || running.joints[i].max != draft.joints[i].max) {
      return true;
    }
  }
  return false;
}

// The trace's columns: the number of robots, their joints and whether they
// carry an object.
bool same_columns(const RunSpec& a, const RunSpec& b) {
  if (a.num_robots() != b.num_robots() || a.cooperative() != b.cooperative()) return false;
  for (int i = 0; i < a.num_robots(); ++i) {
    if (a.robots[static_cast<std::size_t>(i)].robot.n != b.robots[static_cast<std::size_t>(i)].robot.n) return false;
  }
  return true;
}

std::string columns_text(const RunSpec& s) {
  std::string text = std::to_string(s.num_robots()) + (s.num_robots() == 1 ? " robot" : " robots") + " with ";
  for (int i = 0; i < s.num_robots(); ++i) {
    // Appended: GCC 12 warns falsely about "literal" + std::string.
    if (i) text += '/';
    text += std::to_string(s.robots[static_cast<std::size_t>(i)].robot.n);
  }
  return text + " joints";
}

// The outcome of Open, Save or Record: beside their buttons, where the
// user's eyes are, and on the status line.
void report_file(ui::PanelModel& m, const std::string& text, bool ok) {
  m.status = text;
  m.files_note = text;
  m.files_note_ok = ok;
}

// Writes the run with the parameters in force (limits, thresholds, gains,
// target; every robot's) to path; reopening it restores them exactly.
void save_scenario_to(AppState& app, const std::string& path) {
  ui::PanelModel& m = app.panel;
  try {
    write_scenario_file(text_in_force(app.run()), path);
    m.scenario_path = path;
    remember_recent(m.recent_files, path);
    report_file(m, "saved " + path, true);
  } catch (const std::exception& e) {
    report_file(m, std::string("not saved: ") + e.what(), false);
  }
}

// Save: always NAME.toml; an existing file is overwritten only after the
// dialog's Yes.
void save_scenario(AppState& app, OverwriteDialog& overwrite) {
  const SavePlan plan = plan_save(app.panel.scenario_path);
  if (plan.confirm) {
    overwrite.ask(plan.path);
    report_file(app.panel, "overwrite " + plan.path + "?", true);
  } else {
    save_scenario_to(app, plan.path);
  }
}

// A file the load-time conditions refused: when the plan of check --fix
// makes it pass (one robot), offer it beside Open as --set values.
void offer_open_fix(ui::PanelModel& m) {
  try {
    const RunSpec spec = load_run_arg(m.scenario_path, {}, LoadFor::Check);
    if (spec.robots.size() != 1) return;
    const RobotSpec& r = spec.robots.front();
    const FixPlan plan = plan_fix(condition_inputs(r, spec.sim));
    if (!plan.fixed || plan.changes.empty()) return;
    m.open_fix_path = m.scenario_path;
    for (const Fix& f : plan.changes) {
      m.open_fix_sets.push_back({f.key, fix_value_text(f)});
    }
  } catch (const std::exception&) {
    // Refused by another rule too: nothing to offer.
  }
}

// Open: load and validate the file named in the panel, then start over on it.
void open_scenario(AppState& app, const std::vector<Override>& sets = {}) {
  ui::PanelModel& m = app.panel;
  m.open_fix_path.clear();
  m.open_fix_sets.clear();
  try {
    const RunSpec s = load_run_arg(m.scenario_path, sets);
    if (app.tracing() && !same_columns(s, app.run().spec())) {
      report_file(m,
                  "not opened: the trace being written has the columns of " + columns_text(app.run().spec()) +
                      ", this scenario " + columns_text(s),
                  false);
      return;
    }
    app.replace(s);
    // A refusal of the last scenario's edits no longer applies.
    m.rejected_key.clear();
    m.rejected_message.clear();
    m.fix_offered = false;
    remember_recent(m.recent_files, s.source);
    std::string text = "opened " + s.source;
    for (const Override& o : sets) text += " --set " + o.key + "=" + o.value;
    report_file(m, text, true);
  } catch (const std::exception& e) {
    report_file(m, std::string("not opened: ") + e.what(), false);
    offer_open_fix(m);
  }
}

ParamSet in_force(const Run& run, int robot) {
  const Simulation& sim = run.robot(robot);
  return {robot, sim.controller().params(), sim.robot_spec().robot, run.spec().sim};
}

struct Applied {
  bool limits = false;     // the joint limits changed
  bool restarted = false;  // a new [sim]: the run started over at t = 0
};

// Puts a parameter set in force on its robot: the limits, then the
// controller parameters, then the transport's shared rate (sim/run.hpp);
// then, for a new clock, restarts the run on all of it (a step size cannot
// change under a running integrator and its histories).
Applied apply_set(AppState& app, const ParamSet& set) {
  ++app.changes;
  Simulation& sim = app.run().robot(set.robot);
  Applied a;
  a.limits = limits_edited(sim.robot_spec().robot, set.limits);
  if (a.limits) sim.set_joint_limits(set.limits);
  sim.set_controller_params(set.params);
  app.run().share_path_rate();
  if (!(set.sim == app.run().spec().sim)) {
    app.restart_with(set.sim);
    a.restarted = true;
  }
  return a;
}

// The same for a set the panel's drafts do not hold yet (undo, redo, reset
// to file): the panel shows that robot and its values afterwards.
void put_in_force(AppState& app, const ParamSet& set) {
  apply_set(app, set);
  app.panel.robot = set.robot;
  app.panel.rejected_key.clear();
  app.panel.rejected_message.clear();
  app.panel.fix_offered = false;
  ui::sync_drafts(app.run(), app.panel);
}

void undo_or_redo(AppState& app, bool undo) {
  const auto now = [&](int robot) { return in_force(app.run(), robot); };
  const std::optional<ParamSet> set = undo ? app.edits.undo(now) : app.edits.redo(now);
  if (!set) {
    app.panel.status = undo ? "nothing to undo" : "nothing to redo";
    return;
  }
  const ParamSet before = now(set->robot);
  put_in_force(app, *set);
  char when[48];
  std::snprintf(when, sizeof when, " (at t = %.3f s)", app.run().time());
  app.panel.status = std::string(undo ? "undone: " : "redone: ") + describe_change(before, *set) + when;
}

}  // namespace

void undo_edit(AppState& app) { undo_or_redo(app, true); }
void redo_edit(AppState& app) { undo_or_redo(app, false); }

void apply_requests(const ui::PanelRequests& r, AppState& app, FrameRecorder& recorder, OverwriteDialog& overwrite) {
  ui::PanelModel& m = app.panel;
  if (r.toggle_pause) m.paused = !m.paused;
  if (r.step) {
    m.paused = true;
    app.step_requested = true;
  }
  if (r.reset) {
    app.reset();
    m.status = "reset to t = 0";
  }
  if (r.apply_params) {
    // The edits are the chosen robot's.
    app.edits.applied(in_force(app.run(), m.robot));
    const double t = app.run().robot(m.robot).time();
    const Applied applied = apply_set(app, {m.robot, m.draft, m.draft_robot, m.draft_sim});
    const bool limits = applied.limits;
    char text[192];
    if (applied.restarted) {
      const SimParams& c = app.run().spec().sim;
      std::snprintf(text, sizeof text,
                    "applied at t = %.3f s: a new [sim] (dt %.4g s, duration %.4g s, tolerance %.4g m), so the run "
                    "restarts at t = 0",
                    t, c.dt, c.duration, c.tolerance);
    } else if (app.run().num_robots() > 1) {
      std::snprintf(text, sizeof text, "applied to robot %d at t = %.3f s", m.robot, t);
    } else {
      std::snprintf(text, sizeof text, "applied at t = %.3f s", t);
    }
    // Keep the q* message of the limit edit, if any, in front.
    m.status = (limits && m.status.rfind("kept q*", 0) == 0 ? m.status + "; " : "") + text;
    if (limits && app.run().robot(m.robot).kinematics().d_feas < 0.0) {  // the run in force (it may be new)
      m.status += "; q is outside the new limits: m brings it back";
    }
  }
  if (r.apply_target) app.set_target(m.draft_target);
  if (r.undo) undo_edit(app);
  if (r.redo) redo_edit(app);
  if (r.reset_to_file) {
    // The chosen robot's parameters as its file gave them: one more edit,
    // so undo takes it back.
    const RobotSpec& file = app.file_spec().robots[static_cast<std::size_t>(m.robot)];
    app.edits.applied(in_force(app.run(), m.robot));
    put_in_force(app, {m.robot, file.controller, file.robot, app.file_spec().sim});
    m.status = "parameters as in the file";
  }
  if (r.apply_fix) {
    // The suggested fix of the refused edit, now in the drafts: an edit
    // like any other, so undo takes it back.
    app.edits.applied(in_force(app.run(), m.robot));
    apply_set(app, {m.robot, m.draft, m.draft_robot, m.draft_sim});
    m.status = "applied the suggested fix: " + m.fix_text;
    m.rejected_key.clear();
    m.rejected_message.clear();
    m.fix_offered = false;
    ui::sync_drafts(app.run(), m);
  }
  if (r.restore_session) {
    m.scenario_path = m.restore_path;
    open_scenario(app);
    if (m.files_note_ok) {
      std::error_code ec;
      std::filesystem::remove(m.restore_path, ec);  // this window keeps them now
      report_file(m, "restored the last session's parameters from " + m.restore_path, true);
      m.restore_path.clear();
    }
  }
  if (r.open_with_fix) {
    m.scenario_path = m.open_fix_path;
    const std::vector<Override> sets = m.open_fix_sets;
    open_scenario(app, sets);
  }
  if (r.save_scenario) save_scenario(app, overwrite);
  if (r.open_scenario) open_scenario(app);
  if (r.start_recording) {
    try {
      recorder.start(m.record_dir, app.run(), app.camera);
      m.recording = true;
      m.recorded_frames = 0;
      report_file(m, "recording to " + m.record_dir + "/frame_NNNNNN.png", true);
    } catch (const std::exception& e) {
      report_file(m, std::string("cannot record: ") + e.what(), false);
    }
  }
  if (r.stop_recording) {
    m.recording = false;
    try {
      recorder.stop();
      report_file(m, "recorded " + std::to_string(recorder.frames()) + " frames to " + m.record_dir, true);
    } catch (const std::exception& e) {
      report_file(m, std::string("recording not finished: ") + e.what(), false);
    }
  }
}

void open_dropped_file(AppState& app, const std::string& path) {
  if (!is_scenario_file_name(path)) {
    report_file(app.panel, "not opened: " + path + ": not a .toml scenario file", false);
    return;
  }
  app.panel.scenario_path = path;
  open_scenario(app);
}

void draw_overwrite_dialog(AppState& app, OverwriteDialog& overwrite) {
  switch (overwrite.draw()) {
    case OverwriteDialog::Answer::Yes:
      save_scenario_to(app, overwrite.path());
      break;
    case OverwriteDialog::Answer::No:
      report_file(app.panel, "not saved: kept " + overwrite.path(), true);
      break;
    case OverwriteDialog::Answer::None:
      break;
  }
}

}  // namespace mm::app

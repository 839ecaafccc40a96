#include "app/panel_actions.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include "app/scenario_file.hpp"
#include "core/scenario/scenario_loader.hpp"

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

// Writes the scenario with the parameters in force (limits, thresholds,
// gains, target) to path; reopening it restores them exactly.
void save_scenario_to(AppState& app, const std::string& path) {
  ui::PanelModel& m = app.panel;
  try {
    write_scenario_file(app.sim.scenario(), path);
    m.scenario_path = path;
    m.status = "saved " + path;
  } catch (const std::exception& e) {
    m.status = std::string("not saved: ") + e.what();
  }
}

// Save: always NAME.toml; an existing file is overwritten only after the
// dialog's Yes.
void save_scenario(AppState& app, OverwriteDialog& overwrite) {
  const SavePlan plan = plan_save(app.panel.scenario_path);
  if (plan.confirm) {
    overwrite.ask(plan.path);
    app.panel.status = "overwrite " + plan.path + "?";
  } else {
    save_scenario_to(app, plan.path);
  }
}

// Open: load and validate the file named in the panel, then start over on it.
void open_scenario(AppState& app) {
  ui::PanelModel& m = app.panel;
  try {
    const Scenario s = load_scenario_arg(m.scenario_path);
    if (app.tracing() && s.robot.n != app.sim.scenario().robot.n) {
      m.status = "not opened: the trace being written has " +
                 std::to_string(app.sim.scenario().robot.n) + " joints, this scenario " +
                 std::to_string(s.robot.n);
      return;
    }
    app.sim.replace_scenario(s);
    app.world = World(app.sim.scenario());
    app.reset();
    m.status = "opened " + s.source;
  } catch (const std::exception& e) {
    m.status = std::string("not opened: ") + e.what();
  }
}

}  // namespace

void apply_requests(const ui::PanelRequests& r, AppState& app, FrameRecorder& recorder,
                    OverwriteDialog& overwrite) {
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
    const bool limits = limits_edited(app.sim.scenario().robot, m.draft_robot);
    if (limits) app.sim.set_joint_limits(m.draft_robot);
    app.sim.set_controller_params(m.draft);
    char text[96];
    std::snprintf(text, sizeof text, "applied at t = %.3f s", app.sim.time());
    // Keep the q* message of the limit edit, if any, in front.
    m.status = (limits && m.status.rfind("kept q*", 0) == 0 ? m.status + "; " : "") + text;
    if (limits && app.sim.kinematics().d_feas < 0.0) {
      m.status += "; q is outside the new limits: m brings it back";
    }
  }
  if (r.apply_target && std::isfinite(m.draft_target.x()) && std::isfinite(m.draft_target.y())) {
    app.sim.set_target(m.draft_target);
  }
  if (r.save_scenario) save_scenario(app, overwrite);
  if (r.open_scenario) open_scenario(app);
  if (r.start_recording) {
    try {
      recorder.start(m.record_dir, app.sim, app.camera);
      m.recording = true;
      m.recorded_frames = 0;
      m.status = "recording to " + m.record_dir + "/frame_NNNNNN.png";
    } catch (const std::exception& e) {
      m.status = std::string("cannot record: ") + e.what();
    }
  }
  if (r.stop_recording) {
    m.recording = false;
    try {
      recorder.stop();
      m.status = "recorded " + std::to_string(recorder.frames()) + " frames to " + m.record_dir;
    } catch (const std::exception& e) {
      m.status = std::string("recording not finished: ") + e.what();
    }
  }
}

void open_dropped_file(AppState& app, const std::string& path) {
  if (!is_scenario_file_name(path)) {
    app.panel.status = "not opened: " + path + ": not a .toml scenario file";
    return;
  }
  app.panel.scenario_path = path;
  open_scenario(app);
}

void draw_overwrite_dialog(AppState& app, OverwriteDialog& overwrite) {
  switch (overwrite.draw()) {
    case OverwriteDialog::Answer::Yes: save_scenario_to(app, overwrite.path()); break;
    case OverwriteDialog::Answer::No: app.panel.status = "not saved: kept " + overwrite.path(); break;
    case OverwriteDialog::Answer::None: break;
  }
}

}  // namespace mm::app

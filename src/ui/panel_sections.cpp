#include "ui/panel_sections.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // RenderCheckMark
#include <imgui_stdlib.h>    // InputText on std::string
#include <algorithm>
#include <vector>
#include "core/control/q_star_fit.hpp"
#include "core/spec/param_table.hpp"
#include "core/util/number_text.hpp"
#include "scene/notation.hpp"
#include "ui/mode_badge.hpp"
#include "ui/panel_edit.hpp"
#include "ui/run_controls.hpp"
#include "ui/text_wrap.hpp"
#include <cmath>
#include <cstdio>
#include "ui/panel_widgets.hpp"

namespace mm::ui {

void simulation_section(const Run& run, PanelModel& m, PanelRequests& r) {
  if (!section("Simulation", m)) return;
  if (m.interactive) {
    run_controls(m.paused, m.speed, r);
  }
  const Simulation& sim = run.robot(m.robot);
  ImGui::Text("t = %.3f s", run.time());
  ImGui::SameLine();
  mode_badge(sim.mode());
  if (m.interactive) {  // offline, a frame's wall time means nothing
    ImGui::SameLine();
    ImGui::Text("frame %.1f ms", m.frame_ms);
  }
  if (!m.progress.empty()) ImGui::TextUnformatted(m.progress.c_str());
  // [sim] is the run's clock: an applied edit restarts the run at t = 0
  // (app/panel_actions.cpp). Offline, one line.
  const SimParams& sp = run.spec().sim;
  if (m.interactive) {
    for (const ParamInfo& row : param_table()) {
      if (row.section == "sim") {
        // What the window does at T, beside what T is.
        const std::string tip =
            param_tooltip(row) + (row.name == "duration" ? "\nThe window pauses when t reaches T, with a note; "
                                                           "Space runs on past it. The plots and the trace keep going."
                                                         : "");
        number_field(run, m, r, scene::param_symbol(row), row.key(), &(m.draft_sim.*row.sim_number), tip);
      }
    }
  } else {
    ImGui::Text("dt %.4g s, duration %.4g s, tolerance %.3g m", sp.dt, sp.duration, sp.tolerance);
  }
  if (m.sim_lagging) ImGui::TextColored(kRed, "the sim cannot keep up at x%.1f", m.speed);
}

void reference_section(const Run& run, const Simulation& sim, PanelModel& m, PanelRequests& r) {
  // Offline, a transport's reference is said by the Object section.
  if (!section("Reference", m, run.transport() == nullptr)) return;
  const Path& path = sim.path();
  if (run.transport()) {
    ImGui::TextWrapped("the robot's grasp point on the object's path (section Object)");
  } else if (path.kind == PathKind::SetPoint) {
    // Applied when the drag or the typing ends, as every other number.
    const auto target_tip = [](const char* axis) {
      return std::string(axis) + "  (target." + axis + ")\nThe set-point's " + axis +
             " in the world frame: the e law (13) drives the EE there [m]\n" + see_docs("e (13)");
    };
    const std::string x_tip = target_tip("x"), y_tip = target_tip("y");
    bool changed = param(m, "x", "target.x", &m.draft_target.x(), "%.4g", x_tip.c_str());
    changed |= param(m, "y", "target.y", &m.draft_target.y(), "%.4g", y_tip.c_str());
    if (changed) r.apply_target = std::isfinite(m.draft_target.x()) && std::isfinite(m.draft_target.y());
  } else {
    ImGui::Text("%s path, %.2f m/s, s = %.3f m", std::string(path_kind_name(path.kind)).c_str(), path.speed,
                sim.path_s());
    ImGui::TextWrapped("s advances only in e and in the first half of e -> t (Remark 3).");
  }
  ImGui::Text("error %.4f m", sim.tracking_error());
}

// Several robots: which one the editors below act on, and each one's
// state at a glance.
void robots_section(const Run& run, PanelModel& m) {
  if (run.num_robots() < 2 || !section("Robots", m)) return;
  for (int i = 0; i < run.num_robots(); ++i) {
    const Simulation& r = run.robot(i);
    const Kinematics& k = r.kinematics();
    const ControllerParams& p = r.controller().params();
    // Keyed "robots.I", as --set names the robot, so that --print-item
    // finds the button (src/app/item_probe.hpp).
    const std::string key = "robots." + std::to_string(i);
    ImGui::PushID(key.c_str());
    if (m.interactive) {
      const bool chosen = ImGui::RadioButton("##v", m.robot == i);
      note_item(m, key.c_str());
      if (chosen && m.robot != i) {
        m.robot = i;
        m.rejected_key.clear();
        m.rejected_message.clear();
        sync_drafts(run, m);
      }
      ImGui::SameLine();
      ImGui::Text("robot %d", i);
    } else {
      ImGui::Text("robot %d%s", i, m.robot == i ? "*" : " ");
    }
    ImGui::SameLine();
    mode_badge(r.mode());
    ImGui::SameLine();
    // Red past the switching thresholds (e leaves there), as the overlay.
    ImGui::TextColored(k.jpinv() > p.rho_switch ? kRed : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s %.2f",
                       scene::sym(scene::Sym::Jpinv), k.jpinv());
    ImGui::SameLine();
    ImGui::TextColored(k.d_feas < p.eps_e_switch ? kRed : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s %.2f",
                       scene::sym(scene::Sym::DFeas), k.d_feas);
    ImGui::PopID();
  }
  if (m.interactive) ImGui::TextDisabled("the sections below are robot %d's", m.robot);
}

void transport_section(const Run& run, const PanelModel& m) {
  if (!run.transport() || !section("Object", m)) return;
  const double length = run.transport()->path_length();
  ImGui::Text("s = %.3f / %.3f m", std::min(run.path_s(), length), length);
  ImGui::SameLine();
  const PathState state = path_state(run);
  if (state == PathState::Held) {
    ImGui::TextColored(ImVec4(0.8f, 0.5f, 0.0f, 1), "%s", path_state_name(state));
  } else {
    ImGui::TextUnformatted(path_state_name(state));
  }
  ImGui::Text("rate %.3f of %.3g m/s", run.path_rate(), run.spec().transport->object_path.speed);
  // Offline (a frame cannot scroll) the rule is left to docs/controller.md.
  if (m.interactive) ImGui::TextWrapped("s advances only while every robot is in e or in the first half of e -> t.");
  const Pose2 ref = run.reference_pose(), fit = run.fitted_pose();
  ImGui::Text("object off its reference %.4f m", (fit.p - ref.p).norm());
}

void switching_section(const Run& run, PanelModel& m, PanelRequests& r) {
  if (!section("Switching", m, false)) return;
  if (m.interactive) {
    // The edits applied so far (Ctrl+Z, Ctrl+Shift+Z), and the file's values.
    if (ImGui::SmallButton("Undo")) r.undo = true;
    ImGui::SameLine();
    if (ImGui::SmallButton("Redo")) r.redo = true;
    ImGui::SameLine();
    if (ImGui::SmallButton("Reset to file")) r.reset_to_file = true;
  }
  ParamGroup group = ParamGroup::Switching;
  for (const ParamInfo& row : param_table()) {
    if (row.group == ParamGroup::Sim) continue;  // fixed for a run: shown in "Simulation"
    if (row.group != group) {
      ImGui::Separator();
      group = row.group;
    }
    param_row(run, row, m, r);
  }
}

void joints_section(const Run& run, PanelModel& m, PanelRequests& r) {
  if (!section("Joints", m, false)) return;
  const Simulation& sim = run.robot(m.robot);
  const Robot& robot = sim.robot_spec().robot;
  const State& s = sim.state();
  for (int i = 0; i < robot.n; ++i) {
    // No PushID: the fields' keys are unique, and --print-item finds them
    // by key alone (ui::PanelModel::item_rects).
    Joint& j = m.draft_robot.joints[i];
    const bool prismatic = j.type == JointType::Prismatic;
    ImGui::Text("q%d %s  q = %+.4f %s", i + 1, prismatic ? "P" : "R", s.q[i], prismatic ? "m" : "rad");
    const std::string base = joint_key(i) + ".";
    const std::string unit = prismatic ? " [m]" : " [rad]";
    std::string q = "q";  // built by appending: GCC 12 warns (-Wrestrict) at "q" + to_string
    q += std::to_string(i + 1);
    number_field(run, m, r, "q*", base + "q_star", &m.draft.q_star[i],
                 q + "*  (" + base + "q_star)\nThe configuration m (18) drives the arm to; m hands back to e within " +
                     scene::in_notation("delta^m'") + " of it (16)" + unit + "\n" +
                     see_docs("m (18), with the sign corrected"));
    if (j.has_min() && j.has_max()) {
      // (11): d(q, F^c) >= eps^e from these in every mode.
      const auto limit_tip = [&](const char* end, const char* which) {
        return q + " " + end + "  (" + base + end + ")\nJoint " + q + "'s " + which + " limit: the joint keeps " +
               scene::in_notation("eps^e") + " from it in every mode (11)" + unit + "\n" + see_docs("Conventions");
      };
      const std::string min_tip = limit_tip("min", "lower"), max_tip = limit_tip("max", "upper");
      // Which field was committed is what its own call says: the draft may
      // hold the typed value for frames before the commit, so comparing it
      // with the value before would name the other field.
      const bool min_edited = param(m, "min", (base + "min").c_str(), &j.min, "%.4g", min_tip.c_str());
      const bool max_edited = param(m, "max", (base + "max").c_str(), &j.max, "%.4g", max_tip.c_str());
      if (min_edited || max_edited) {
        // q* is kept inside narrowed limits (core/control/q_star_fit.hpp).
        const std::string fitted = fit_q_star_to_limits(m.draft_robot, m.draft);
        const std::string key = base + (min_edited ? "min" : "max");
        commit(run, m, r, key, number_text(min_edited ? j.min : j.max));
        if (!fitted.empty() && m.rejected_key.empty()) m.status = fitted;
      }
      rejection(m, r, (base + "min").c_str());
      rejection(m, r, (base + "max").c_str());
      // Margin to the nearer limit, as a fraction of the half range.
      const double margin = std::min(s.q[i] - j.min, j.max - s.q[i]);
      const float frac = static_cast<float>(std::clamp(margin / (0.5 * (j.max - j.min)), 0.0, 1.0));
      ImGui::PushStyleColor(ImGuiCol_PlotHistogram, margin < m.draft.eps_e_switch ? kRed : kGreen);
      char overlay[32];
      std::snprintf(overlay, sizeof overlay, "margin %.3f", margin);
      ImGui::ProgressBar(frac, ImVec2(200, 0), overlay);
      ImGui::PopStyleColor();
    } else {
      ImGui::TextDisabled(i == 0 ? "unconstrained (on the circle)" : "no limits");
    }
  }
}

void conditions_section(PanelModel& m) {
  if (!section("Conditions", m)) return;
  // Offline (render --panel) a frame cannot scroll: the conditions that
  // hold are counted, and only those that fail are listed.
  int holding = 0;
  for (const Condition& c : m.conditions) holding += c.ok;
  if (!m.interactive) {
    verdict(holding == static_cast<int>(m.conditions.size()));
    ImGui::Text("%d of %d conditions hold", holding, static_cast<int>(m.conditions.size()));
  }
  for (const Condition& c : m.conditions) {
    if (!m.interactive && c.ok) continue;
    verdict(c.ok);
    const ImVec4 col = c.ok ? ImGui::GetStyleColorVec4(ImGuiCol_Text)
                            : (c.severity == Severity::Error ? kRed : ImVec4(0.8f, 0.5f, 0.0f, 1));
    ImGui::PushStyleColor(ImGuiCol_Text, col);
    text_wrapped(scene::in_notation(c.rule) + "  (" + scene::in_notation(c.detail) + ")" +
                 (!c.ok && c.severity == Severity::Warning ? " - warning" : ""));
    ImGui::PopStyleColor();
  }
  // The drafts are always the running set (ui/panel_edit.hpp); the last
  // rejected edit is named here too, in case its field is scrolled away.
  if (!m.rejected_message.empty()) ImGui::TextColored(kRed, "%s", scene::in_notation(m.rejected_message).c_str());
}

// The scenario picker: a shipped scenario by name, or a recent file;
// choosing one opens it as Open does. Each entry is an item for
// --print-item: scenarios.NAME, recent.I.
void scenario_picker(PanelModel& m, PanelRequests& r) {
  ImGui::SetNextItemWidth(-1);
  // As tall as the window allows: the shipped scenarios and the recent
  // files (about 20 rows) show without scrolling the list.
  const bool open = ImGui::BeginCombo("##picker", "open a scenario or a recent file", ImGuiComboFlags_HeightLargest);
  note_item(m, "files.picker");
  if (!open) return;
  const auto entry = [&](const std::string& label, const std::string& path, const std::string& key) {
    if (ImGui::Selectable(label.c_str(), m.scenario_path == path)) {
      m.scenario_path = path;
      r.open_scenario = true;
    }
    note_item(m, key.c_str());
  };
  ImGui::TextDisabled("scenarios");
  for (const std::string& name : m.scenario_names) entry(name, name, "scenarios." + name);
  if (!m.recent_files.empty()) {
    ImGui::Separator();
    ImGui::TextDisabled("recent files");
    for (std::size_t i = 0; i < m.recent_files.size(); ++i) {
      entry(m.recent_files[i] + "##recent", m.recent_files[i], "recent." + std::to_string(i));
    }
  }
  ImGui::EndCombo();
}

void files_section(PanelModel& m, PanelRequests& r) {
  // Closed when the window opens; its header is noted as files.section
  // too (section.NAME has no spaces).
  const bool open = section("Scenario and recording", m, false, ImGuiTreeNodeFlags_None);
  note_item(m, "files.section");
  if (!open) return;
  if (m.interactive) {
    scenario_picker(m, r);
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##path", &m.scenario_path);
    note_item(m, "files.path");
  } else {
    ImGui::TextWrapped("scenario: %s", m.scenario_path.c_str());
  }
  if (m.interactive) {
    if (ImGui::Button("Open")) r.open_scenario = true;
    note_item(m, "files.open");
    ImGui::SameLine();
    if (ImGui::Button("Save")) r.save_scenario = true;
    note_item(m, "files.save");
    if (!m.restore_path.empty()) {
      if (ImGui::Button("Restore the last session")) r.restore_session = true;
      note_item(m, "files.restore");
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The last window did not exit cleanly; opens the parameters it had in force:\n%s",
                          m.restore_path.c_str());
      }
    }
    if (!m.open_fix_path.empty()) {
      // A refused file that the plan fixes (app/panel_actions.cpp).
      if (ImGui::Button("Apply the suggested fix")) r.open_with_fix = true;
      note_item(m, "files.fix");
      std::string sets;
      for (const Override& o : m.open_fix_sets) sets += (sets.empty() ? "" : " ") + ("--set " + o.key + "=" + o.value);
      ImGui::SameLine();
      ImGui::TextDisabled("%s", sets.c_str());
    }
    if (ImGui::Button(m.recording ? "Stop recording" : "Record PNGs")) {
      (m.recording ? r.stop_recording : r.start_recording) = true;
    }
    if (!m.files_note.empty()) {
      if (!m.files_note_ok) ImGui::PushStyleColor(ImGuiCol_Text, kRed);
      text_wrapped(m.files_note);
      if (!m.files_note_ok) ImGui::PopStyleColor();
      note_item(m, "files.note");
    }
  }
  if (m.recording) ImGui::Text("recording to %s: %d frames", m.record_dir.c_str(), m.recorded_frames);
}

}  // namespace mm::ui

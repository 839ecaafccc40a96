#include "ui/panel.hpp"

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
#include "ui/panel_plots.hpp"
#include "ui/panel_sections.hpp"
#include "ui/panel_widgets.hpp"
#include <cmath>
#include <cstdio>

namespace mm::ui {

std::string see_docs(std::string_view heading) { return "See docs/controller.md, \"" + std::string(heading) + "\"."; }

std::string param_tooltip(const ParamInfo& row) {
  const std::string symbol = row.type == ParamType::Flag ? std::string(row.label) : scene::param_symbol(row);
  return symbol + "  (" + row.key() + ")\n" + scene::in_notation(row.meaning) +
         (row.unit.empty() ? "" : " [" + std::string(row.unit) + "]") +
         (row.doc.empty() ? "" : "\n" + see_docs(row.doc));
}

const PanelSection* find_panel_section(const std::string& name) {
  for (const PanelSection& s : kPanelSections) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

std::string panel_sections_rule(const std::vector<std::string>& names) {
  std::string known;
  for (const PanelSection& s : kPanelSections) known.append(known.empty() ? "" : ", ").append(s.name);
  if (names.empty()) return "no section named; give a comma-separated list of " + known;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (!find_panel_section(name)) {
      return (name.empty() ? std::string("an empty section name") : "unknown section '" + name + "'") +
             "; give a comma-separated list of " + known;
    }
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), name) != names.begin() + static_cast<long>(i)) {
      return "section '" + name + "' is given twice";
    }
  }
  return {};
}

const char* key_help() {
  // A no-break space (U+00A0) ties each key to its action, so that the
  // wrap (at spaces only) never leaves "C" at a line's end and "centre"
  // on the next.
  return "F1\u00a0help  Space\u00a0run/pause  N\u00a0step  R\u00a0reset  +/-\u00a0speed  H\u00a0panel  "
         "C\u00a0centre  F\u00a0follow  F12\u00a0screenshot  Q\u00a0quit";
}

PathState path_state(const Run& run) {
  if (run.path_finished()) return PathState::Finished;
  return run.path_rate() > 0.0 ? PathState::Moving : PathState::Held;
}

const char* path_state_name(PathState s) {
  switch (s) {
    case PathState::Moving:
      return "moving";
    case PathState::Held:
      return "held (a robot is out of e)";
    case PathState::Finished:
      return "at the end";
  }
  return "";
}

void sync_drafts(const Run& run, PanelModel& m) {
  m.robot = std::clamp(m.robot, 0, run.num_robots() - 1);
  const Simulation& sim = run.robot(m.robot);
  m.draft = sim.controller().params();
  m.draft_robot = sim.robot_spec().robot;
  m.draft_target = sim.path().target;
  m.draft_sim = run.spec().sim;
  validate_drafts(run, m);
}

void validate_drafts(const Run& run, PanelModel& m) {
  const Simulation& sim = run.robot(m.robot);
  // The loader's value rules first (a bad value makes the rules after it
  // meaningless), then the load-time conditions.
  m.conditions = check_param_values(m.draft, m.draft_robot.n);
  if (m.conditions.empty()) m.conditions = check_sim_values(m.draft_sim);
  if (m.conditions.empty()) m.conditions = check_joint_limits(m.draft_robot);
  if (m.conditions.empty()) {
    const SimParams& c = m.draft_sim;
    m.conditions = check_conditions(m.draft_robot, m.draft, sim.state(), c.dt, c.duration);
    // A new clock is every robot's: the others' conditions under it too.
    const bool new_clock = !(c == run.spec().sim);
    for (int i = 0; new_clock && i < run.num_robots(); ++i) {
      if (i == m.robot) continue;
      const Simulation& other = run.robot(i);
      for (Condition& oc :
           check_conditions(other.robot_spec().robot, other.controller().params(), other.state(), c.dt, c.duration)) {
        if (oc.ok) continue;
        oc.rule = "robot " + std::to_string(i) + ": " + oc.rule;
        m.conditions.push_back(std::move(oc));
      }
    }
  }
  m.draft_valid = true;
  for (const Condition& c : m.conditions) {
    // The live state outside F (or (11)) after a narrowed limit is not the
    // edit's fault: m brings it back.
    if (!c.ok && c.severity == Severity::Error && !c.about_q0) m.draft_valid = false;
  }
}

void record_plots(const Run& run, PanelModel& m) {
  while (m.plots.size() < static_cast<std::size_t>(run.num_robots())) m.plots.emplace_back(8192);
  const auto finite = [](double v) { return std::isfinite(v) ? static_cast<float>(v) : NAN; };
  for (int i = 0; i < run.num_robots(); ++i) {
    const Simulation& sim = run.robot(i);
    const Kinematics& k = sim.kinematics();
    const Controls& u = sim.controls();
    m.plots[static_cast<std::size_t>(i)].push(
        sim.time(), {static_cast<float>(static_cast<int>(sim.mode().mode)), finite(k.jpinv()), finite(k.d_feas),
                     static_cast<float>(std::abs(k.align)), static_cast<float>(u.u_v), static_cast<float>(u.u_w),
                     static_cast<float>(u.u_q[0])});
  }
}

void clear_plots(PanelModel& m) {
  for (PlotBuffer& b : m.plots) b.clear();
}

PanelRequests draw_panel(const Run& run, PanelModel& m, float width, float height) {
  PanelRequests r;
  m.readout.clear();  // set again while a plot is hovered
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.92f);
  // The scroll bar is always there in the window, so that the content
  // does not get narrower (and wrapped text taller, moving every field
  // under it) the frame the panel's content first outgrows the window.
  ImGui::Begin("mmsim", nullptr, m.interactive ? ImGuiWindowFlags_AlwaysVerticalScrollbar : 0);
  // The window's keys; a frame drawn offline takes none, so it has no hints.
  if (m.interactive) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    text_wrapped(key_help());
    ImGui::PopStyleColor();
    note_item(m, "panel.keys");
  }
  // The status takes one line, clipped, with the whole text in its
  // tooltip: a message never moves the fields under the user's pointer,
  // and no empty band waits for a long one. Offline there is no pointer,
  // so the whole text is drawn.
  if (m.interactive) {
    ImGui::BeginChild("##status", ImVec2(0.0f, ImGui::GetTextLineHeightWithSpacing()), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::TextUnformatted(m.status.c_str());
    ImGui::EndChild();
    note_item(m, "panel.status");
    if (!m.status.empty() && ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      text_wrapped(m.status, ImGui::GetFontSize() * 30.0f);
      ImGui::EndTooltip();
    }
  } else if (!m.status.empty()) {
    text_wrapped(m.status);
  }
  m.robot = std::clamp(m.robot, 0, run.num_robots() - 1);
  simulation_section(run, m, r);
  robots_section(run, m);
  transport_section(run, m);
  const Simulation& sim = run.robot(m.robot);
  reference_section(run, sim, m, r);
  switching_section(run, m, r);
  joints_section(run, m, r);
  conditions_section(m);
  plots_section(sim, m);
  files_section(m, r);
  // Where the panel's content ends (panel.end): inside the frame, every
  // section is visible without scrolling.
  ImGui::Dummy(ImVec2(0.0f, 0.0f));
  note_item(m, "panel.end");
  if (m.item_rects != nullptr) {  // the panel's own place: "panel"
    const ImVec2 a = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    (*m.item_rects)["panel"] = ItemRect{a.x, a.y, a.x + size.x, a.y + size.y};
  }
  ImGui::End();
  return r;
}

}  // namespace mm::ui

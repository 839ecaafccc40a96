#include "ui/panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // RenderCheckMark
#include <imgui_stdlib.h>    // InputText on std::string

#include <algorithm>

#include "core/control/q_star_fit.hpp"
#include "core/scenario/param_table.hpp"
#include "ui/mode_badge.hpp"
#include "ui/run_controls.hpp"
#include <cmath>
#include <cstdio>

namespace mm::ui {

namespace {

const ImVec4 kRed{0.85f, 0.15f, 0.15f, 1};
const ImVec4 kGreen{0.15f, 0.6f, 0.25f, 1};

// A check mark or a cross drawn in the text line (the default font has no
// such glyphs).
void verdict(bool ok) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float s = ImGui::GetTextLineHeight();
  if (ok) {
    ImGui::RenderCheckMark(dl, ImVec2(p.x + 1, p.y + 1), ImGui::GetColorU32(kGreen), s - 2);
  } else {
    const ImU32 c = ImGui::GetColorU32(kRed);
    dl->AddLine(ImVec2(p.x + 2, p.y + 2), ImVec2(p.x + s - 2, p.y + s - 2), c, 2.0f);
    dl->AddLine(ImVec2(p.x + s - 2, p.y + 2), ImVec2(p.x + 2, p.y + s - 2), c, 2.0f);
  }
  ImGui::Dummy(ImVec2(s, s));
  ImGui::SameLine();
}

// An input for one parameter, labelled "symbol  key", with a tooltip when
// given. Returns true on edit.
bool param(const char* symbol, const char* key, double* v, bool interactive, const char* fmt = "%.4g",
           const char* tooltip = nullptr) {
  ImGui::PushID(key);
  ImGui::SetNextItemWidth(90);
  bool changed = false;
  if (interactive) {
    changed = ImGui::InputDouble("##v", v, 0.0, 0.0, fmt, ImGuiInputTextFlags_EnterReturnsTrue);
  } else {
    ImGui::Text(fmt, *v);
  }
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::SameLine();
  ImGui::Text("%-8s %s", symbol, key);
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::PopID();
  return changed;
}

// One row of the parameter table (core/scenario/param_table.hpp) as an
// editor of the draft. Returns true on edit.
bool param_row(const ParamInfo& row, ControllerParams& p, int n_joints, bool interactive) {
  const std::string key = row.key(), label(row.label), tip(row.meaning);
  const std::string tooltip = tip + (row.unit.empty() ? "" : " [" + std::string(row.unit) + "]");
  if (row.type == ParamType::Number) {
    return param(label.c_str(), key.c_str(), &(p.*row.controller_number), interactive, "%.4g", tooltip.c_str());
  }
  if (row.type == ParamType::Flag) {
    bool& value = p.*row.controller_flag;
    bool changed = false;
    ImGui::PushID(key.c_str());
    if (interactive) {
      changed = ImGui::Checkbox(label.c_str(), &value);
    } else {
      ImGui::Text("%s: %s", label.c_str(), value ? "on" : "off");
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip.c_str());
    ImGui::PopID();
    return changed;
  }
  // JointNumbers: one editor per joint, keyed as --set would name it.
  bool changed = false;
  VecQ& values = p.*row.joint_numbers;
  for (int i = 0; i < n_joints && i < values.size(); ++i) {
    const std::string joint_key = key + "." + std::to_string(i);
    const std::string joint_label = label + std::to_string(i + 1);
    changed |= param(joint_label.c_str(), joint_key.c_str(), &values[i], interactive, "%.4g", tooltip.c_str());
  }
  return changed;
}

// A plot with horizontal threshold lines, drawn with the draw list: the
// last window_s seconds of one series.
struct Threshold {
  float value;
  ImU32 color;
};

void plot(const char* title, const PanelModel& m, int series, float lo, float hi,
          std::initializer_list<Threshold> lines, float height = 70) {
  ImGui::TextUnformatted(title);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + w, p0.y + height), IM_COL32(250, 250, 250, 255));
  dl->AddRect(p0, ImVec2(p0.x + w, p0.y + height), IM_COL32(180, 180, 180, 255));
  const int n = m.plots.size();
  if (n > 1) {
    const double t1 = m.plots.time(n - 1), t0 = t1 - m.plot_window_s;
    auto px = [&](double t, float v) {
      const float x = p0.x + static_cast<float>((t - t0) / m.plot_window_s) * w;
      const float y = p0.y + height - (std::clamp(v, lo, hi) - lo) / (hi - lo) * height;
      return ImVec2(x, y);
    };
    for (const Threshold& th : lines) {
      const ImVec2 a = px(t0, th.value), b = px(t1, th.value);
      dl->AddLine(a, b, th.color, 1.0f);
    }
    ImVec2 prev{};
    bool have = false;
    for (int i = 0; i < n; ++i) {
      if (m.plots.time(i) < t0) continue;
      const float v = m.plots.value(series, i);
      if (!std::isfinite(v)) {
        have = false;
        continue;
      }
      const ImVec2 q = px(m.plots.time(i), v);
      if (have) dl->AddLine(prev, q, IM_COL32(30, 30, 30, 255), 1.2f);
      prev = q;
      have = true;
    }
  }
  ImGui::Dummy(ImVec2(w, height));
}

void simulation_section(const Simulation& sim, PanelModel& m, PanelRequests& r) {
  if (!ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (m.interactive) {
    run_controls(m.paused, m.speed, r);
  }
  ImGui::Text("t = %.3f s", sim.time());
  ImGui::SameLine();
  mode_badge(sim.mode());
  ImGui::SameLine();
  ImGui::Text("frame %.1f ms", m.frame_ms);
  // [sim] is fixed for a run (a new dt or duration takes a reload).
  const SimParams& sp = sim.scenario().sim;
  ImGui::Text("dt %.4g s, duration %.4g s, tolerance %.3g m", sp.dt, sp.duration, sp.tolerance);
  if (m.sim_lagging) ImGui::TextColored(kRed, "the sim cannot keep up at x%.1f", m.speed);
}

void reference_section(const Simulation& sim, PanelModel& m, PanelRequests& r) {
  if (!ImGui::CollapsingHeader("Reference", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Path& path = sim.scenario().path;
  if (path.kind == PathKind::SetPoint) {
    bool changed = param("x", "target.x", &m.draft_target.x(), m.interactive);
    changed |= param("y", "target.y", &m.draft_target.y(), m.interactive);
    if (changed) r.apply_target = std::isfinite(m.draft_target.x()) && std::isfinite(m.draft_target.y());
  } else {
    ImGui::Text("%s path, %.2f m/s, s = %.3f m", std::string(path_kind_name(path.kind)).c_str(),
                path.speed, sim.path_s());
    ImGui::TextWrapped("s advances only in e and in the first half of e -> t (Remark 3).");
  }
  ImGui::Text("error %.4f m", sim.tracking_error());
}

void switching_section(const Simulation& sim, PanelModel& m, PanelRequests& r) {
  (void)sim;
  if (!ImGui::CollapsingHeader("Switching", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ControllerParams& p = m.draft;
  bool c = false;
  ParamGroup group = ParamGroup::Switching;
  for (const ParamInfo& row : param_table()) {
    if (row.group == ParamGroup::Sim) continue;  // fixed for a run: shown in "Simulation"
    if (row.group != group) {
      ImGui::Separator();
      group = row.group;
    }
    c |= param_row(row, p, m.draft_robot.n, m.interactive);
  }
  if (c) {
    validate_drafts(sim, m);
    r.apply_params = m.draft_valid;
  }
}

void joints_section(const Simulation& sim, PanelModel& m, PanelRequests& r) {
  if (!ImGui::CollapsingHeader("Joints", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Robot& robot = sim.scenario().robot;
  const State& s = sim.state();
  for (int i = 0; i < robot.n; ++i) {
    ImGui::PushID(i);
    Joint& j = m.draft_robot.joints[i];
    const bool prismatic = j.type == JointType::Prismatic;
    ImGui::Text("q%d %s  q = %+.3f  q* = %+.3f", i + 1, prismatic ? "P" : "R", s.q[i],
                m.draft.q_star[i]);
    if (j.has_min() && j.has_max()) {
      bool c = false;
      if (m.interactive) {
        float lim[2] = {static_cast<float>(j.min), static_cast<float>(j.max)};
        ImGui::SetNextItemWidth(200);
        const float span = prismatic ? 2.0f : 3.1416f;
        if (ImGui::DragFloat2("min / max", lim, 0.01f, -span, span, "%.3f")) {
          j.min = lim[0];
          j.max = lim[1];
          c = true;
        }
      } else {
        ImGui::Text("limits [%.3f, %.3f]", j.min, j.max);
      }
      // Margin to the nearer limit, as a fraction of the half range.
      const double margin = std::min(s.q[i] - j.min, j.max - s.q[i]);
      const float frac = static_cast<float>(std::clamp(margin / (0.5 * (j.max - j.min)), 0.0, 1.0));
      ImGui::PushStyleColor(ImGuiCol_PlotHistogram, margin < m.draft.eps_e_switch ? kRed : kGreen);
      char overlay[32];
      std::snprintf(overlay, sizeof overlay, "margin %.3f", margin);
      ImGui::ProgressBar(frac, ImVec2(200, 0), overlay);
      ImGui::PopStyleColor();
      if (c) {
        const std::string fitted = fit_q_star_to_limits(m.draft_robot, m.draft);
        if (!fitted.empty()) m.status = fitted;
        validate_drafts(sim, m);
        r.apply_params = m.draft_valid;
      }
    } else {
      ImGui::TextDisabled(i == 0 ? "unconstrained (on the circle)" : "no limits");
    }
    ImGui::PopID();
  }
}

void conditions_section(PanelModel& m) {
  if (!ImGui::CollapsingHeader("Conditions", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (const Condition& c : m.conditions) {
    verdict(c.ok);
    const ImVec4 col = c.ok ? ImGui::GetStyleColorVec4(ImGuiCol_Text)
                            : (c.severity == Severity::Error ? kRed : ImVec4(0.8f, 0.5f, 0.0f, 1));
    ImGui::PushStyleColor(ImGuiCol_Text, col);
    ImGui::TextWrapped("%s  (%s)%s", c.rule.c_str(), c.detail.c_str(),
                       !c.ok && c.severity == Severity::Warning ? " - warning" : "");
    ImGui::PopStyleColor();
  }
  if (!m.draft_valid) ImGui::TextColored(kRed, "not applied: fix the rules in red first");
}

void plots_section(const Simulation& sim, PanelModel& m) {
  if (!ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const ControllerParams& p = sim.controller().params();
  if (m.interactive) {
    ImGui::SetNextItemWidth(160);
    ImGui::SliderFloat("window [s]", &m.plot_window_s, 2.0f, 60.0f, "%.0f");
  }
  const ImU32 red = IM_COL32(220, 40, 40, 255), orange = IM_COL32(230, 140, 20, 255);
  plot("mode (e m p t) and ||J+||: rho (red), rho' (orange)", m, kJpinv, 0.0f,
       static_cast<float>(p.rho * 1.2), {{static_cast<float>(p.rho), red}, {static_cast<float>(p.rho_switch), orange}});
  plot("mode: e=0 m=1 p=2 t=3", m, kMode, -0.2f, 3.2f, {}, 40);
  plot("d(q,F^c): eps^e (red), eps^e' (orange)", m, kDFeas, 0.0f, 1.0f,
       {{static_cast<float>(p.eps_e), red}, {static_cast<float>(p.eps_e_switch), orange}});
  plot("align [m]: +-eps^m' (orange), +-delta^p (green)", m, kAlign, -2.0f, 2.0f,
       {{static_cast<float>(p.eps_m_switch), orange}, {static_cast<float>(-p.eps_m_switch), orange},
        {static_cast<float>(p.delta_p), IM_COL32(40, 160, 60, 255)},
        {static_cast<float>(-p.delta_p), IM_COL32(40, 160, 60, 255)}});
  plot("u_v [m/s]", m, kUv, static_cast<float>(-p.u_v_max), static_cast<float>(p.u_v_max), {{0.0f, IM_COL32(160, 160, 160, 255)}}, 50);
  plot("u_w [rad/s]", m, kUw, static_cast<float>(-p.u_w_max), static_cast<float>(p.u_w_max), {{0.0f, IM_COL32(160, 160, 160, 255)}}, 50);
}

void files_section(PanelModel& m, PanelRequests& r) {
  if (!ImGui::CollapsingHeader("Scenario and recording")) return;
  if (m.interactive) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##path", &m.scenario_path);
  } else {
    ImGui::TextWrapped("scenario: %s", m.scenario_path.c_str());
  }
  if (m.interactive) {
    if (ImGui::Button("Open")) r.open_scenario = true;
    ImGui::SameLine();
    if (ImGui::Button("Save")) r.save_scenario = true;
    if (ImGui::Button(m.recording ? "Stop recording" : "Record PNGs")) {
      (m.recording ? r.stop_recording : r.start_recording) = true;
    }
  }
  if (m.recording) ImGui::Text("recording to %s: %d frames", m.record_dir.c_str(), m.recorded_frames);
}

}  // namespace

const char* key_help() {
  return "Space run/pause  N step  R reset  +/- speed  H panel  C centre  F follow  F12 screenshot  Q quit";
}

void sync_drafts(const Simulation& sim, PanelModel& m) {
  m.draft = sim.controller().params();
  m.draft_robot = sim.scenario().robot;
  m.draft_target = sim.scenario().path.target;
  validate_drafts(sim, m);
}

void validate_drafts(const Simulation& sim, PanelModel& m) {
  // The loader's value rules first (a bad value makes the rules after it
  // meaningless), then the load-time conditions.
  m.conditions = check_param_values(m.draft, m.draft_robot.n);
  if (m.conditions.empty()) {
    m.conditions = check_conditions(m.draft_robot, m.draft, sim.state(), sim.scenario().sim.dt,
                                    sim.scenario().sim.duration);
  }
  m.draft_valid = true;
  for (const Condition& c : m.conditions) {
    // The live state outside F (or (11)) after a narrowed limit is not the
    // edit's fault: m brings it back.
    if (!c.ok && c.severity == Severity::Error && !c.about_q0) m.draft_valid = false;
  }
}

void record_plots(const Simulation& sim, PanelModel& m) {
  const Kinematics& k = sim.kinematics();
  const Controls& u = sim.controls();
  const auto finite = [](double v) { return std::isfinite(v) ? static_cast<float>(v) : NAN; };
  m.plots.push(sim.time(), {static_cast<float>(static_cast<int>(sim.mode().mode)), finite(k.jpinv()),
                            finite(k.d_feas), static_cast<float>(k.align), static_cast<float>(u.u_v),
                            static_cast<float>(u.u_w), static_cast<float>(u.u_q[0])});
}

PanelRequests draw_panel(const Simulation& sim, PanelModel& m, float width, float height) {
  PanelRequests r;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("mmsim");
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", key_help());
  ImGui::PopStyleColor();
  if (!m.status.empty()) ImGui::TextWrapped("%s", m.status.c_str());
  simulation_section(sim, m, r);
  reference_section(sim, m, r);
  switching_section(sim, m, r);
  joints_section(sim, m, r);
  conditions_section(m);
  plots_section(sim, m);
  files_section(m, r);
  ImGui::End();
  return r;
}

}  // namespace mm::ui

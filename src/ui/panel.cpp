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

// Text wrapped at spaces only, so that no number is split across lines
// (ui/text_wrap.hpp); the group keeps every line at the x of the first, as
// TextWrapped does after SameLine.
void text_wrapped(const std::string& text) {
  const auto measure = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
  ImGui::BeginGroup();
  for (const std::string& line : wrap_at_spaces(text, ImGui::GetContentRegionAvail().x, measure))
    ImGui::TextUnformatted(line.c_str());
  ImGui::EndGroup();
}

// Notes where the item just drawn is, under `key`, if the model asks.
void note_item(const PanelModel& m, const char* key) {
  if (m.item_rects == nullptr) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  (*m.item_rects)[key] = ui::ItemRect{a.x, a.y, b.x, b.y};
}

// The rule a rejected edit of this field broke, in red under it, and the
// nearest set that passes as a button (its change in the tooltip).
void rejection(PanelModel& m, PanelRequests& r, const char* key) {
  if (m.rejected_key != key) return;
  ImGui::PushStyleColor(ImGuiCol_Text, kRed);
  text_wrapped(scene::in_notation(m.rejected_message));
  ImGui::PopStyleColor();
  if (!m.fix_offered || !m.interactive) return;
  ImGui::PushID(key);
  if (ImGui::Button("Apply the suggested fix")) {
    m.draft = m.fix_params;
    m.draft_robot = m.fix_robot;
    r.apply_fix = true;
  }
  note_item(m, (std::string("fix.") + key).c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.fix_text.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("%s", m.fix_text.c_str());
  ImGui::PopID();
}

// How the editor of a field was used this frame.
enum class Edit { None, Changing, Ended };

// The one editor of every number: a drag field. Drag to scrub (Shift: x10,
// Alt: x0.01), click, double-click or Ctrl+click to type (Enter, Tab or a
// click elsewhere ends the typing, Esc puts back the value it started
// from). The value changes in the drafts as it goes; Ended is returned
// once, when the drag or the typing ends with a value other than the one
// it started from: only then is the edit validated and applied.
Edit number_editor(PanelModel& m, const char* key, double* v, const char* fmt) {
  ImGui::SetNextItemWidth(90);
  // A step of one hundredth of the value's decade per pixel (0.01 for 4,
  // 0.001 for 0.15), fixed when the edit starts, so that a long drag does
  // not speed up as the value grows.
  const bool editing = m.edit_key == key;
  const double mag = std::abs(editing ? m.edit_from : *v);
  const double speed = mag > 0 && std::isfinite(mag) ? std::pow(10.0, std::floor(std::log10(mag))) * 0.01 : 0.01;
  ImGui::DragScalar("##v", ImGuiDataType_Double, v, static_cast<float>(speed), nullptr, nullptr, fmt);
  note_item(m, key);
  if (ImGui::IsItemActivated()) {
    m.edit_key = key;
    m.edit_from = *v;
  }
  if (ImGui::IsItemDeactivated() && m.edit_key == key) {
    m.edit_key.clear();
    if (ImGui::IsItemDeactivatedAfterEdit() && !(*v == m.edit_from)) return Edit::Ended;
    *v = m.edit_from;  // nothing changed (or Esc): the value in force
    return Edit::None;
  }
  return ImGui::IsItemActive() ? Edit::Changing : Edit::None;
}

// A number of one parameter: its editor (or, offline, its value), then its
// symbol and key, with the tooltip on both. Returns true when an edit ended.
bool param(PanelModel& m, const std::string& symbol, const char* key, double* v, const char* fmt = "%.4g",
           const char* tooltip = nullptr) {
  ImGui::PushID(key);
  bool ended = false;
  const float x = ImGui::GetCursorPosX();
  if (m.interactive) {
    ended = number_editor(m, key, v, fmt) == Edit::Ended;
  } else {
    ImGui::Text(fmt, *v);
    note_item(m, key);
  }
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  // The symbol and the key in columns: the font is proportional.
  ImGui::SameLine(x + 98.0f);
  ImGui::TextUnformatted(symbol.c_str());
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::SameLine(x + 168.0f);
  ImGui::TextDisabled("%s", key);
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::PopID();
  return ended;
}

// Validates the edit of `key` (now in the drafts) and asks to apply it, or
// puts the drafts back to what runs (ui/panel_edit.hpp).
void commit(const Run& run, PanelModel& m, PanelRequests& r, const std::string& key, const std::string& shown) {
  if (accept_edit(run, m, key, shown)) {
    r.apply_params = true;
  } else {
    m.status = m.rejected_message;
  }
}

// One number field of the drafts: edited, validated, applied or reverted.
void number_field(const Run& run, PanelModel& m, PanelRequests& r, const std::string& label, const std::string& key,
                  double* v, const std::string& tooltip) {
  if (param(m, label, key.c_str(), v, "%.4g", tooltip.empty() ? nullptr : tooltip.c_str())) {
    commit(run, m, r, key, number_text(*v));
  }
  rejection(m, r, key.c_str());
}

}  // namespace

std::string see_docs(std::string_view heading) { return "See docs/controller.md, \"" + std::string(heading) + "\"."; }

std::string param_tooltip(const ParamInfo& row) {
  const std::string symbol = row.type == ParamType::Flag ? std::string(row.label) : scene::param_symbol(row);
  return symbol + "  (" + row.key() + ")\n" + scene::in_notation(row.meaning) +
         (row.unit.empty() ? "" : " [" + std::string(row.unit) + "]") +
         (row.doc.empty() ? "" : "\n" + see_docs(row.doc));
}

namespace {

// One row of the parameter table (core/spec/param_table.hpp) as an
// editor of the drafts.
void param_row(const Run& run, const ParamInfo& row, PanelModel& m, PanelRequests& r) {
  ControllerParams& p = m.draft;
  // The symbol in the notation of the overlay and the plots (ρ', or rho'
  // without the font); a flag is named in words.
  const std::string key = row.key(),
                    label = row.type == ParamType::Flag ? std::string(row.label) : scene::param_symbol(row);
  const std::string tooltip = param_tooltip(row);
  if (row.type == ParamType::Number) {
    number_field(run, m, r, label, key, &(p.*row.controller_number), tooltip);
    return;
  }
  if (row.type == ParamType::Flag) {
    bool& value = p.*row.controller_flag;
    ImGui::PushID(key.c_str());
    bool changed = false;
    if (m.interactive) {
      changed = ImGui::Checkbox(label.c_str(), &value);
    } else {
      ImGui::Text("%s: %s", label.c_str(), value ? "on" : "off");
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip.c_str());
    ImGui::PopID();
    if (changed) commit(run, m, r, key, value ? "true" : "false");
    rejection(m, r, key.c_str());
    return;
  }
  // JointNumbers: one editor per joint, keyed as --set would name it.
  VecQ& values = p.*row.joint_numbers;
  for (int i = 0; i < m.draft_robot.n && i < values.size(); ++i) {
    number_field(run, m, r, label + std::to_string(i + 1), key + "." + std::to_string(i), &values[i], tooltip);
  }
}

// The plots' colours: a hard bound solid red, a switching threshold dashed
// red (as in render --plot), a reference line grey, the series ink.
const ImU32 kBoundCol = IM_COL32(214, 39, 40, 255);
const ImU32 kZeroCol = IM_COL32(160, 160, 160, 255);
const ImU32 kInkCol = IM_COL32(30, 30, 30, 255);
const ImU32 kAxisText = IM_COL32(90, 90, 90, 255);

// A horizontal line across the plot: a bound, a threshold or zero; named
// in the legend unless its label is empty (the mirror -eps of +eps).
struct Threshold {
  float value;
  ImU32 color;
  bool dashed = false;
  std::string label = {};
};

// The plot area of one plot: a left margin for the y axis's numbers, and
// the value range padded by 8 % so that no line sits on the border.
struct PlotArea {
  ImVec2 p0, p1;  // inner rectangle [px]
  float lo, hi;   // value range shown
  float y(float v) const { return p1.y - (std::clamp(v, lo, hi) - lo) / (hi - lo) * (p1.y - p0.y); }
};

constexpr float kAxis = 34.0f;  // room for "-1.5" left of a plot [px]

PlotArea plot_frame(float lo, float hi, float height) {
  const ImVec2 c = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const float pad = 0.08f * (hi - lo);
  PlotArea a{{c.x + kAxis, c.y}, {c.x + w, c.y + height}, lo - pad, hi + pad};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a.p0, a.p1, IM_COL32(250, 250, 250, 255));
  dl->AddRect(a.p0, a.p1, IM_COL32(180, 180, 180, 255));
  ImGui::Dummy(ImVec2(w, height));
  return a;
}

// A short sample of a line [px], solid or dashed, in the text line.
void line_swatch(ImU32 color, bool dashed, float thickness) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = 18.0f, y = p.y + 0.5f * ImGui::GetTextLineHeight();
  if (dashed) {
    for (float x = 0; x < w; x += 8.0f) dl->AddLine(ImVec2(p.x + x, y), ImVec2(p.x + std::min(x + 4.0f, w), y), color);
  } else {
    dl->AddLine(ImVec2(p.x, y), ImVec2(p.x + w, y), color, thickness);
  }
  ImGui::Dummy(ImVec2(w, ImGui::GetTextLineHeight()));
  ImGui::SameLine(0.0f, 3.0f);
}

// The plot's title line as its legend: the series in ink, then each named
// line in its style with its value ("ρ' = 4"), wrapping as room runs out.
void legend(const std::string& series, const std::vector<Threshold>& lines) {
  const float right = ImGui::GetWindowContentRegionMax().x;
  const auto entry = [&](ImU32 color, bool dashed, float thickness, const std::string& text) {
    const float w = 21.0f + ImGui::CalcTextSize(text.c_str()).x;
    if (ImGui::GetCursorPosX() + w > right) ImGui::NewLine();
    line_swatch(color, dashed, thickness);
    ImGui::TextUnformatted(text.c_str());
    ImGui::SameLine(0.0f, 12.0f);
  };
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kAxis);
  entry(kInkCol, false, 1.5f, series);
  for (const Threshold& th : lines) {
    if (!th.label.empty()) entry(th.color, th.dashed, 1.0f, th.label);
  }
  ImGui::NewLine();
}

// A y-axis number at value v, right-aligned left of the plot.
void y_label(const PlotArea& a, float v) {
  char text[16];
  std::snprintf(text, sizeof text, "%.3g", v);
  const ImVec2 size = ImGui::CalcTextSize(text);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddText(ImVec2(a.p0.x - size.x - 4.0f, a.y(v) - 0.5f * size.y), kAxisText, text);
  dl->AddLine(ImVec2(a.p0.x - 3.0f, a.y(v)), ImVec2(a.p0.x, a.y(v)), kAxisText);
}

void h_line(const PlotArea& a, const Threshold& th) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float y = a.y(th.value);
  if (!th.dashed) {
    dl->AddLine(ImVec2(a.p0.x, y), ImVec2(a.p1.x, y), th.color, 1.0f);
    return;
  }
  for (float x = a.p0.x; x < a.p1.x; x += 8.0f) {
    dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4.0f, a.p1.x), y), th.color, 1.0f);
  }
}

// The chosen robot's samples over the last window_s seconds, mapped across
// the plot area: samples is null while there are fewer than two.
struct TimeWindow {
  const PlotBuffer* samples = nullptr;
  double t0 = 0.0, span = 1.0;  // [s]
  float x0 = 0.0f, x1 = 0.0f;   // [px]
  float x(double t) const { return x0 + static_cast<float>((t - t0) / span) * (x1 - x0); }
  double t(float x) const { return t0 + static_cast<double>((x - x0) / (x1 - x0)) * span; }
};

TimeWindow time_window(const PanelModel& m, const PlotArea& a) {
  TimeWindow w;
  if (m.plots.empty()) return w;
  const PlotBuffer& pb = m.plots[static_cast<std::size_t>(m.robot)];
  if (pb.size() < 2) return w;
  w.samples = &pb;
  w.span = m.plot_window_s;
  w.t0 = pb.time(pb.size() - 1) - w.span;
  w.x0 = a.p0.x;
  w.x1 = a.p1.x;
  return w;
}

// The largest |value| of a series over the chosen robot's plot window.
float window_max(const PanelModel& m, int series) {
  if (m.plots.empty()) return 0.0f;
  const PlotBuffer& pb = m.plots[static_cast<std::size_t>(m.robot)];
  if (pb.size() == 0) return 0.0f;
  return pb.max_abs(series, pb.time(pb.size() - 1) - m.plot_window_s);
}

// Under the pointer (the window only): a vertical line at the sample
// nearest to it in time, and the read-out of that sample as a tooltip.
// The read-out is also kept in m.readout, for --echo-input.
void hover_readout(PanelModel& m, const PlotArea& a, const TimeWindow& w, int series, const char* name) {
  if (!m.interactive || w.samples == nullptr || !ImGui::IsWindowHovered() || !ImGui::IsMouseHoveringRect(a.p0, a.p1))
    return;
  const int i = w.samples->nearest(w.t(ImGui::GetIO().MousePos.x));
  if (i < 0 || w.samples->time(i) < w.t0) return;
  const float x = w.x(w.samples->time(i));
  ImGui::GetWindowDrawList()->AddLine(ImVec2(x, a.p0.y), ImVec2(x, a.p1.y), IM_COL32(120, 120, 120, 200));
  m.readout = readout_text(*w.samples, i, series, name);
  ImGui::SetTooltip("%s", m.readout.c_str());
}

// A plot's key for --print-item: plot.NAME, NAME its trace column.
std::string plot_key(int series) {
  switch (series) {
    case kMode:
      return "plot.mode";
    case kJpinv:
      return "plot.jpinv";
    case kDFeas:
      return "plot.d_feas";
    case kAlign:
      return "plot.align";
    case kUv:
      return "plot.u_v";
    case kUw:
      return "plot.u_w";
    default:
      return "plot." + std::to_string(series);
  }
}

// The last window_s seconds of one series, with its legend, its
// thresholds, the range's ends and every threshold numbered on the y axis.
void plot(const std::string& name, PanelModel& m, int series, float lo, float hi, const std::vector<Threshold>& lines,
          float height = 70) {
  legend(name, lines);
  const PlotArea a = plot_frame(lo, hi, height);
  note_item(m, plot_key(series).c_str());
  // Numbers at the range's ends and at each line, none within 11 px of
  // another (the font is 13 px high).
  std::vector<float> labelled;
  const auto label = [&](float v) {
    for (float y : labelled) {
      if (std::abs(y - a.y(v)) < 11.0f) return;
    }
    labelled.push_back(a.y(v));
    y_label(a, v);
  };
  label(lo);
  label(hi);
  if (lo < 0.0f && hi > 0.0f) label(0.0f);
  for (const Threshold& th : lines) {
    h_line(a, th);
    label(th.value);
  }
  const TimeWindow w = time_window(m, a);
  if (w.samples == nullptr) return;
  const PlotBuffer& pb = *w.samples;
  const int n = pb.size();
  const double t0 = w.t0;
  const auto x_of = [&](double t) { return w.x(t); };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 prev{};
  bool have = false;
  for (int i = 0; i < n; ++i) {
    if (pb.time(i) < t0) continue;
    const float v = pb.value(series, i);
    if (!std::isfinite(v)) {
      have = false;
      continue;
    }
    const ImVec2 q(x_of(pb.time(i)), a.y(v));
    if (have) dl->AddLine(prev, q, kInkCol, 1.2f);
    prev = q;
    have = true;
  }
  hover_readout(m, a, w, series, name.c_str());
}

// The mode over the window: one row per mode, labelled e m p t on the y
// axis, each stretch drawn in its mode's colour (the mode table).
void mode_plot(PanelModel& m) {
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kAxis);
  ImGui::TextUnformatted("mode");
  const PlotArea a = plot_frame(0.0f, 3.0f, 48.0f);
  note_item(m, plot_key(kMode).c_str());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (const ModeInfo& mi : kModeTable) {
    const char text[2] = {mi.letter, 0};
    const float y = a.y(static_cast<float>(static_cast<int>(mi.mode)));
    dl->AddText(ImVec2(a.p0.x - 12.0f, y - 0.5f * ImGui::GetTextLineHeight()), kAxisText, text);
    dl->AddLine(ImVec2(a.p0.x, y), ImVec2(a.p1.x, y), IM_COL32(225, 225, 225, 255));
  }
  const TimeWindow w = time_window(m, a);
  if (w.samples == nullptr) return;
  const PlotBuffer& pb = *w.samples;
  const int n = pb.size();
  const double t0 = w.t0;
  const auto x_of = [&](double t) { return w.x(t); };
  for (int i = 1; i < n; ++i) {
    if (pb.time(i) < t0) continue;
    const int mode = static_cast<int>(pb.value(kMode, i - 1));
    const ImU32 col = ImGui::GetColorU32(mode_colour(static_cast<Mode>(mode)));
    const float y = a.y(static_cast<float>(mode));
    dl->AddLine(ImVec2(x_of(std::max(t0, pb.time(i - 1))), y), ImVec2(x_of(pb.time(i)), y), col, 3.0f);
  }
  hover_readout(m, a, w, kMode, "mode");
}

// A section header. The window opens every section but the last; a frame
// rendered offline (render --panel, not interactive) has no scroll bar, so
// there the long editor sections start closed and the conditions and plots
// fit in a 720-pixel frame.
// With render --panel-sections, only the sections named are drawn, open.
bool section(const char* name, const PanelModel& m, bool open_offline = true,
             ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_DefaultOpen) {
  if (!m.interactive) {
    const std::vector<std::string>& chosen = m.offline_sections;
    if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), name) == chosen.end()) return false;
    ImGui::SetNextItemOpen(open_offline || !chosen.empty(), ImGuiCond_Always);
  }
  const bool open = ImGui::CollapsingHeader(name, flags);
  note_item(m, ("section." + std::string(name)).c_str());  // the header, e.g. section.Plots
  return open;
}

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
        number_field(run, m, r, scene::param_symbol(row), row.key(), &(m.draft_sim.*row.sim_number),
                     param_tooltip(row));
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
    const std::string base = "joints." + std::to_string(i) + ".";
    const std::string unit = prismatic ? " [m]" : " [rad]";
    std::string q = "q";  // built by appending: GCC 12 warns (-Wrestrict) at "q" + to_string
    q += std::to_string(i + 1);
    number_field(run, m, r, "q*", base + "q_star", &m.draft.q_star[i],
                 q + "*  (" + base + "q_star)\nThe configuration m (18) drives the arm to; m hands back to e within " +
                     scene::in_notation("delta^m'") + " of it (16)" + unit + "\n" +
                     see_docs("m (18), with the sign corrected"));
    if (j.has_min() && j.has_max()) {
      const double min0 = j.min;
      // (11): d(q, F^c) >= eps^e from these in every mode.
      const auto limit_tip = [&](const char* end, const char* which) {
        return q + " " + end + "  (" + base + end + ")\nJoint " + q + "'s " + which + " limit: the joint keeps " +
               scene::in_notation("eps^e") + " from it in every mode (11)" + unit + "\n" + see_docs("Conventions");
      };
      const std::string min_tip = limit_tip("min", "lower"), max_tip = limit_tip("max", "upper");
      const bool edited = param(m, "min", (base + "min").c_str(), &j.min, "%.4g", min_tip.c_str()) |
                          param(m, "max", (base + "max").c_str(), &j.max, "%.4g", max_tip.c_str());
      if (edited) {
        // q* is kept inside narrowed limits (core/control/q_star_fit.hpp).
        const std::string fitted = fit_q_star_to_limits(m.draft_robot, m.draft);
        const bool min_edited = j.min != min0;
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

void plots_section(const Simulation& sim, PanelModel& m) {
  if (!section("Plots", m)) return;
  const ControllerParams& p = sim.controller().params();
  if (m.interactive) {
    ImGui::SetNextItemWidth(160);
    ImGui::SliderFloat("window [s]", &m.plot_window_s, 2.0f, 60.0f, "%.0f");
  }
  // Offline a frame cannot scroll: the plots of the switching quantities
  // are shorter, and the controls' plots are left out, so that every
  // section fits a 720-pixel frame.
  const float h = m.interactive ? 70.0f : 44.0f;
  mode_plot(m);
  using scene::key_symbol;
  const auto named = [](const std::string& symbol, double v) { return symbol + " = " + number_text(v); };
  // Each range holds its thresholds with room to spare and grows in 1-2-5
  // steps to hold the samples in the window, so that a value past a line is
  // not clipped at the border. ||J^+|| is capped at 2.5 rho: outside e it
  // is unbounded near a singularity, and would flatten the lines that matter.
  const auto fit = [&](int series, float floor) { return std::max(floor, nice_ceil(window_max(m, series))); };
  const float rho = static_cast<float>(p.rho), rho_s = static_cast<float>(p.rho_switch);
  plot(scene::sym(scene::Sym::Jpinv), m, kJpinv, 0.0f, std::min(fit(kJpinv, rho * 1.2f), rho * 2.5f),
       {{rho, kBoundCol, false, named(key_symbol("rho"), p.rho)},
        {rho_s, kBoundCol, true, named(key_symbol("rho_switch"), p.rho_switch)}},
       h);
  const float eps = static_cast<float>(p.eps_e), eps_s = static_cast<float>(p.eps_e_switch);
  plot(scene::sym(scene::Sym::DFeas), m, kDFeas, 0.0f, fit(kDFeas, nice_ceil(2.0f * eps_s)),
       {{eps, kBoundCol, false, named(key_symbol("eps_e"), p.eps_e)},
        {eps_s, kBoundCol, true, named(key_symbol("eps_e_switch"), p.eps_e_switch)}},
       h);
  const float em = static_cast<float>(p.eps_m), em_s = static_cast<float>(p.eps_m_switch),
              dp = static_cast<float>(p.delta_p);
  const float align_max = fit(kAlign, nice_ceil(1.2f * std::max(dp, em_s)));
  const std::string pm = scene::sym(scene::Sym::PlusMinus);
  const auto named_pm = [&](const std::string& symbol, double v) { return symbol + " = " + pm + number_text(v); };
  plot("align [m]", m, kAlign, -align_max, align_max,
       {{em, kBoundCol, false, named_pm(key_symbol("eps_m"), p.eps_m)},
        {-em, kBoundCol},
        {em_s, kBoundCol, true, named_pm(key_symbol("eps_m_switch"), p.eps_m_switch)},
        {-em_s, kBoundCol, true},
        {dp, kZeroCol, true, named_pm(key_symbol("delta_p"), p.delta_p)},
        {-dp, kZeroCol, true}},
       h);
  if (!m.interactive) return;
  const float uv = static_cast<float>(p.u_v_max), uw = static_cast<float>(p.u_w_max);
  plot("u_v [m/s]", m, kUv, -uv, uv, {{0.0f, kZeroCol}}, 50);
  plot("u_w [rad/s]", m, kUw, -uw, uw, {{0.0f, kZeroCol}}, 50);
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
  }
  if (m.recording) ImGui::Text("recording to %s: %d frames", m.record_dir.c_str(), m.recorded_frames);
}

}  // namespace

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
  return "F1 help  Space run/pause  N step  R reset  +/- speed  H panel  C centre  F follow  F12 screenshot  Q quit";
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
                     static_cast<float>(k.align), static_cast<float>(u.u_v), static_cast<float>(u.u_w),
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
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", key_help());
  ImGui::PopStyleColor();
  // The status line has a fixed height (three lines, the rest clipped), so
  // that a message never moves the fields under the user's pointer.
  // Offline there is no pointer, and no room to spare.
  if (m.interactive) {
    ImGui::BeginChild("##status", ImVec2(0.0f, 3.0f * ImGui::GetTextLineHeightWithSpacing()), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  }
  if (!m.status.empty()) ImGui::TextWrapped("%s", m.status.c_str());
  if (m.interactive) ImGui::EndChild();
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
  ImGui::End();
  return r;
}

}  // namespace mm::ui

#include "ui/panel_widgets.hpp"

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
void text_wrapped(const std::string& text, float width) {
  const auto measure = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
  ImGui::BeginGroup();
  for (const std::string& line : wrap_at_spaces(text, width > 0.0f ? width : ImGui::GetContentRegionAvail().x, measure))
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
  note_item(m, (std::string("rejected.") + key).c_str());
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
bool param(PanelModel& m, const std::string& symbol, const char* key, double* v, const char* fmt, const char* tooltip) {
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
    number_field(run, m, r, label + std::to_string(i + 1), key + "." + std::to_string(i + 1), &values[i], tooltip);
  }
}

// A section header. The window opens every section but the last; a frame
// rendered offline (render --panel, not interactive) has no scroll bar, so
// there the long editor sections start closed and the conditions and plots
// fit in a 720-pixel frame.
// With render --panel-sections, only the sections named are drawn, open.
bool section(const char* name, const PanelModel& m, bool open_offline, ImGuiTreeNodeFlags flags) {
  if (!m.interactive) {
    const std::vector<std::string>& chosen = m.offline_sections;
    if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), name) == chosen.end()) return false;
    ImGui::SetNextItemOpen(open_offline || !chosen.empty(), ImGuiCond_Always);
  }
  const bool open = ImGui::CollapsingHeader(name, flags);
  note_item(m, ("section." + std::string(name)).c_str());  // the header, e.g. section.Plots
  return open;
}

}  // namespace mm::ui

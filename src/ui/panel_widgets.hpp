// The panel's widgets, shared by its sections (ui/panel_sections.hpp) and
// its plots (ui/panel_plots.hpp): the field editors with their
// validation, the rejection under a field, section headers, check marks.
#pragma once

#include <imgui.h>

#include <string>

#include "core/spec/param_table.hpp"
#include "ui/panel.hpp"

namespace mm::ui {

extern const ImVec4 kRed;
extern const ImVec4 kGreen;

// A check mark or a cross drawn in the text line (the default font has no
// such glyphs).
void verdict(bool ok);

// Text wrapped at spaces only, so that no number is split across lines
// (ui/text_wrap.hpp); the group keeps every line at the x of the first, as
// TextWrapped does after SameLine.
void text_wrapped(const std::string& text, float width = 0.0f);  // width 0: the space left [px]

// Notes where the item just drawn is, under `key`, if the model asks.
void note_item(const PanelModel& m, const char* key);

// The rule a rejected edit of this field broke, in red under it, and the
// nearest set that passes as a button (its change in the tooltip).
void rejection(PanelModel& m, PanelRequests& r, const char* key);

// How the editor of a field was used this frame.
enum class Edit { None, Changing, Ended };

// The one editor of every number: a drag field. Drag to scrub (Shift: x10,
// Alt: x0.01), click, double-click or Ctrl+click to type (Enter, Tab or a
// click elsewhere ends the typing, Esc puts back the value it started
// from). The value changes in the drafts as it goes; Ended is returned
// once, when the drag or the typing ends with a value other than the one
// it started from: only then is the edit validated and applied.
Edit number_editor(PanelModel& m, const char* key, double* v, const char* fmt);

// A number of one parameter: its editor (or, offline, its value), then its
// symbol and key, with the tooltip on both. Returns true when an edit ended.
bool param(PanelModel& m, const std::string& symbol, const char* key, double* v, const char* fmt = "%.4g",
           const char* tooltip = nullptr);

// Validates the edit of `key` (now in the drafts) and asks to apply it, or
// puts the drafts back to what runs (ui/panel_edit.hpp).
void commit(const Run& run, PanelModel& m, PanelRequests& r, const std::string& key, const std::string& shown);

// One number field of the drafts: edited, validated, applied or reverted.
void number_field(const Run& run, PanelModel& m, PanelRequests& r, const std::string& label, const std::string& key,
                  double* v, const std::string& tooltip);

// One row of the parameter table (core/spec/param_table.hpp) as an
// editor of the drafts.
void param_row(const Run& run, const ParamInfo& row, PanelModel& m, PanelRequests& r);

// A section header. The window opens every section but the last; a frame
// rendered offline (render --panel, not interactive) has no scroll bar, so
// there the long editor sections start closed and the conditions and plots
// fit in a 720-pixel frame.
// With render --panel-sections, only the sections named are drawn, open.
bool section(const char* name, const PanelModel& m, bool open_offline = true,
             ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_DefaultOpen);

}  // namespace mm::ui

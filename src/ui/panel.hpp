// The Dear ImGui panel, shared by the window and by mmsim-headless render
// --panel: one function draws it from the run and an edit model, and says
// what the user asked for. The caller applies the requests; edits of
// parameters are validated against the paper's conditions first. With
// several robots, the editors, conditions and plots are those of the robot
// chosen at the top (PanelModel::robot), with the same rules for each.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/run.hpp"
#include "core/spec/param_table.hpp"
#include "ui/plot_buffer.hpp"

namespace mm::ui {

// Where an editor was drawn this frame, in window points.
struct ItemRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool operator==(const ItemRect&) const = default;
};
// Editors by key, as --set names them (the window's --print-item,
// src/app/item_probe.hpp).
using ItemRects = std::map<std::string, ItemRect>;

// The panel's sections in drawing order: the name render --panel-sections
// knows each by, and its header. Robots and Object appear with several
// robots and with a transport only.
struct PanelSection {
  const char* name;
  const char* title;
};
inline constexpr PanelSection kPanelSections[] = {
    {"simulation", "Simulation"}, {"robots", "Robots"},       {"object", "Object"},
    {"reference", "Reference"},   {"switching", "Switching"}, {"joints", "Joints"},
    {"conditions", "Conditions"}, {"plots", "Plots"},         {"files", "Scenario and recording"},
};
// The section called `name` (e.g. "joints"), or null.
const PanelSection* find_panel_section(const std::string& name);
// Why names cannot be the sections to draw (one unknown, empty or given
// twice, or none at all), with the known names; empty when they can. For
// render --panel-sections and Python's render(panel_sections=...).
std::string panel_sections_rule(const std::vector<std::string>& names);

struct PanelModel {
  bool interactive = true;  // false in headless frames: widgets show, nothing edits
  // Offline only (render --panel-sections): the titles of the sections
  // drawn, each open; empty: every section, with Switching, Joints and
  // Scenario and recording closed so that the rest fits a 720-pixel frame.
  std::vector<std::string> offline_sections;
  bool paused = false;
  double speed = 1.0;        // simulated seconds per wall second, 0.1 .. 10
  double frame_ms = 0.0;     // last frame's wall time [ms]
  bool sim_lagging = false;  // the sim cannot keep up at this speed
  // The run monitor's account of the robot shown so far, as
  // core/sim/summary_format.hpp's progress_text; "" when there is none.
  std::string progress;

  // The robot (0-based) whose parameters the editors show and edit.
  int robot = 0;
  // Drafts of the live edits of that robot: the running values, with at
  // most the one field being edited changed (ui/panel_edit.hpp).
  ControllerParams draft;
  Robot draft_robot;  // joint limits
  Vec2 draft_target = Vec2::Zero();
  SimParams draft_sim;  // [sim], shared by every robot; a new one restarts the run
  bool draft_valid = true;
  std::vector<Condition> conditions;  // of the draft, evaluated live
  std::string status;                 // last message for the user (applied, rejected, saved, ...)
  // The last outcome of Open, Save or Record, shown under their buttons;
  // red unless ok.
  std::string files_note;
  // What an unclean exit of an earlier window left (app/session_file.hpp):
  // offered as Restore under Scenario and recording; "" : nothing.
  std::string restore_path;
  bool files_note_ok = true;
  // The last rejected edit (ui/panel_edit.hpp): its field's key, and the
  // rule it broke, shown in red under that field until the next edit.
  std::string rejected_key;
  std::string rejected_message;
  // The nearest accepted set to the last refused edit (check --fix's plan,
  // core/spec/condition_fixes.hpp), offered as "Apply the suggested fix"
  // under it: the rejected drafts with the plan's controller keys and q*.
  // fix_text: the change, as --set lines. Cleared with the rejection.
  bool fix_offered = false;
  ControllerParams fix_params;
  Robot fix_robot;
  std::string fix_text;
  // A refused Open that the plan fixes: the file, and the --set values that
  // make it load (the button beside Open); empty when none.
  std::string open_fix_path;
  std::vector<Override> open_fix_sets;
  // The field being dragged or typed into (its key), and its value in
  // force when the edit started (ui/panel.cpp, number_editor).
  std::string edit_key;
  double edit_from = 0.0;

  std::vector<PlotBuffer> plots;  // one per robot (record_plots)
  float plot_window_s = 10.0f;
  // The read-out of the plot sample under the pointer this frame, as its
  // tooltip shows it ("t = 1.234 s\n‖J⁺‖ = 3.21"); "" when none.
  std::string readout;

  // When set, every editor drawn notes its rectangle here (test hooks only).
  ItemRects* item_rects = nullptr;

  std::string scenario_path;  // for open / save
  // The scenario picker: the names a bare argument finds (paper_3r, ...)
  // and the files opened or saved this session, the latest first.
  std::vector<std::string> scenario_names;
  std::vector<std::string> recent_files;
  std::string record_dir = "frames";
  bool recording = false;
  int recorded_frames = 0;
};

struct PanelRequests {
  bool toggle_pause = false;
  bool step = false;
  bool reset = false;
  bool apply_params = false;  // draft + draft_robot passed validation
  bool apply_target = false;
  bool open_scenario = false;  // path in model.scenario_path
  bool save_scenario = false;
  bool start_recording = false;
  bool stop_recording = false;
  bool undo = false;  // the last applied edit
  bool redo = false;
  bool reset_to_file = false;    // the chosen robot's parameters as loaded
  bool apply_fix = false;        // the suggested fix of the last refused edit (drafts hold it)
  bool open_with_fix = false;    // Open model.open_fix_path with model.open_fix_sets
  bool restore_session = false;  // Open model.restore_path (app/session_file.hpp)
};

// Copies the chosen robot's current parameters into the drafts.
void sync_drafts(const Run& run, PanelModel& m);
// Records one sample of every robot for the plots (call every few steps).
void record_plots(const Run& run, PanelModel& m);
void clear_plots(PanelModel& m);
// Re-evaluates the conditions of the drafts against the current state.
void validate_drafts(const Run& run, PanelModel& m);

// Draws the panel as one ImGui window docked on the right, width px wide.
PanelRequests draw_panel(const Run& run, PanelModel& m, float width, float height);

// What a transport's shared path parameter does over the coming step.
enum class PathState { Moving, Held, Finished };
PathState path_state(const Run& run);
const char* path_state_name(PathState s);

// The panel's text size [px]: the height of a line of DejaVu Sans (or of
// ProggyClean, without the font file; render/font.hpp).
inline constexpr float kPanelFontPx = 13.0f;

// The panel's width [px] in a frame width px wide: docked on the right.
inline float panel_width_for(int width) { return std::min(440.0f, 0.36f * static_cast<float>(width)); }

// The tooltip of a parameter's editor: its symbol and key, what it does
// (with the paper's equation), its unit, and the section of
// docs/controller.md that explains it.
std::string param_tooltip(const ParamInfo& row);
// "See docs/controller.md, \"HEADING\"."
std::string see_docs(std::string_view heading);

// One line of key help, shown in the panel; F1 in the window lists them all.
const char* key_help();

}  // namespace mm::ui

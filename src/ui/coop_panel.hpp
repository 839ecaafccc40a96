// The Dear ImGui panel of a cooperative run in the window: run/pause/step/
// reset and speed, the time, the shared path parameter and whether it is
// held, and each robot's mode badge with its ||J+|| and d(q, F^c). It shows
// state only: a cooperative scenario's parameters are set in the file or
// with --set robots.I.KEY, so the single-robot panel's threshold, joint
// limit and target editors are not part of it.
#pragma once

#include <string>

#include "core/sim/run.hpp"
#include "ui/panel.hpp"

namespace mm::ui {

struct CoopPanelModel {
  bool paused = false;
  double speed = 1.0;        // simulated seconds per wall second, 0.1 .. 10
  double frame_ms = 0.0;     // smoothed wall time of a frame [ms]
  bool sim_lagging = false;  // the sim cannot keep up at this speed
  std::string status;        // last message for the user (reset, screenshot, ...)
};

// What the shared path parameter does over the coming step.
enum class PathState { Moving, Held, Finished };
PathState path_state(const Run& sim);
const char* path_state_name(PathState s);

// Draws the panel as one ImGui window (named "mmsim", like the single-robot
// one, so the window's dock keeps it on the right), width x height px.
// Only toggle_pause, step and reset are ever requested.
PanelRequests draw_coop_panel(const Run& sim, CoopPanelModel& m, float width, float height);

}  // namespace mm::ui

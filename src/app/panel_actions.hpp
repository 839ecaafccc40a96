// Carries out what the panel asked for in one frame. Parameter edits
// arrive here only once the panel found the draft valid against the
// paper's conditions, so applying them never breaks the run.
#pragma once

#include <string>

#include "app/app_state.hpp"
#include "app/capture.hpp"
#include "app/overwrite_dialog.hpp"
#include "ui/panel.hpp"

namespace mm::app {

// Save asks through overwrite ("Overwrite FILE?") before it replaces a file.
// Ctrl+Z and Ctrl+Shift+Z: the last applied parameter edit undone, or
// an undone one applied again (app/edit_history.hpp).
void undo_edit(AppState& app);
void redo_edit(AppState& app);

void apply_requests(const ui::PanelRequests& r, AppState& app, FrameRecorder& recorder, OverwriteDialog& overwrite);

// A file dropped on the window: a .toml file is opened as the panel's Open
// does (validated; the status line says why not), anything else refused.
void open_dropped_file(AppState& app, const std::string& path);

// Draws Save's "Overwrite FILE?" when it is open, and saves on Yes. Call
// every frame, whether the panel is shown or not.
void draw_overwrite_dialog(AppState& app, OverwriteDialog& overwrite);

}  // namespace mm::app

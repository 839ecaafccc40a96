// Carries out what the panel asked for in one frame. Parameter edits
// arrive here only once the panel found the draft valid against the
// paper's conditions, so applying them never breaks the run.
#pragma once

#include "app/app_state.hpp"
#include "app/capture.hpp"
#include "ui/panel.hpp"

namespace mm::app {

void apply_requests(const ui::PanelRequests& r, AppState& app, FrameRecorder& recorder);

}  // namespace mm::app

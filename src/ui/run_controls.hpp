// Run/Pause, Step, Reset and the speed slider on one line: the top of the
// Simulation section in the single-robot panel and the cooperative one.
#pragma once

#include "ui/panel.hpp"

namespace mm::ui {

// speed [sim s per wall s], edited in place (x0.1 to x10); the buttons set
// their requests in r.
void run_controls(bool paused, double& speed, PanelRequests& r);

}  // namespace mm::ui

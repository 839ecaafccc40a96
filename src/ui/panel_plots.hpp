// The panel's Plots section: the mode, ||J^+||, d(q, F^c) and align over a
// scrolling window, with their thresholds (scene/switching_plots.hpp) and
// a read-out under the pointer; the controls.
#pragma once

#include "core/sim/simulation.hpp"
#include "ui/panel.hpp"

namespace mm::ui {

void plots_section(const Simulation& sim, PanelModel& m);

}  // namespace mm::ui

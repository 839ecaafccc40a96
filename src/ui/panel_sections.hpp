// The panel's sections but the plots (ui/panel_plots.hpp), each drawn by
// draw_panel (ui/panel.hpp) in the order of kPanelSections.
#pragma once

#include "core/sim/run.hpp"
#include "ui/panel.hpp"

namespace mm::ui {

void simulation_section(const Run& run, PanelModel& m, PanelRequests& r);

void reference_section(const Run& run, const Simulation& sim, PanelModel& m, PanelRequests& r);

// Several robots: which one the editors below act on, and each one's
// state at a glance.
void robots_section(const Run& run, PanelModel& m);

void transport_section(const Run& run, const PanelModel& m);

void switching_section(const Run& run, PanelModel& m, PanelRequests& r);

void joints_section(const Run& run, PanelModel& m, PanelRequests& r);

void conditions_section(PanelModel& m);

// The scenario picker: a shipped scenario by name, or a recent file;
// choosing one opens it as Open does. Each entry is an item for
// --print-item: scenarios.NAME, recent.I.
void scenario_picker(PanelModel& m, PanelRequests& r);

void files_section(PanelModel& m, PanelRequests& r);

}  // namespace mm::ui

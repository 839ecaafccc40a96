// The one table of the switching plots: for each of ||J^+||, d(q, F^c) and
// |align|, its title, its threshold lines and its range rule. The window's
// Plots section (ui/panel_plots.cpp) and render --plot (offscreen/plot.cpp)
// both draw these, so the two agree.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/control/params.hpp"

namespace mm::scene {

enum class PlotQuantity { Jpinv, DFeas, AbsAlign };

struct PlotLine {
  double value;
  bool dashed;        // a switching threshold; solid: a bound the run keeps
  bool reference;     // a reference line (drawn grey), not a rule's threshold
  std::string label;  // "ρ' = 4", in the notation of the overlay and the panel
};

struct SwitchingPlot {
  PlotQuantity quantity;
  std::string title;  // "‖J⁺‖ [1/m]"
  std::vector<PlotLine> lines;
  double floor = 0.0;                                    // the range's top holds every line with room
  double cap = std::numeric_limits<double>::infinity();  // and never exceeds this
  // The top of the range [0, top] for the largest sample `peak` in view:
  // 1-2-5 steps that hold the peak, at least the floor, at most the cap.
  double top(double peak) const;
};

// The plots in force for parameters p, in drawing order.
std::vector<SwitchingPlot> switching_plots(const ControllerParams& p);

// The smallest 1, 2 or 5 times a power of ten >= v; 0 for v <= 0 or NaN.
double nice_ceil(double v);

}  // namespace mm::scene

// The plots' axes as plain numbers, apart from Dear ImGui: where the time
// ticks go, and where threshold lines are drawn so that lines a few pixels
// apart stay apart (ui/panel_plots.cpp draws both).
#pragma once

#include <vector>

namespace mm::ui {

// The spacing of the time ticks [s] for a window of span_s seconds drawn
// width_px pixels wide: the smallest 1, 2 or 5 times a power of ten that
// keeps ticks at least min_px apart.
double time_tick_step(double span_s, float width_px, float min_px = 50.0f);

// The drawn heights [px, y down] of lines at heights ys: each at its own
// height, unless two would come closer than min_gap, which would blur them
// into one band; then they are spread apart, in their order, by as little
// as keeps min_gap between neighbours. Equal heights are one line: they
// stay together.
std::vector<float> spread_lines(const std::vector<float>& ys, float min_gap);

}  // namespace mm::ui

// sweep --compare --plot and sweep-compare --plot: a paired comparison
// (core/study/paired_compare.hpp) as a chart. Left, the ECDF of
// t_converged on each side over the paired samples: the fraction converged
// by t, which ends at the side's converged fraction; right, the histogram of
// the paired differences B - A with lines at 0 and at their median. Built
// as a Scene in pixels (plot_camera), so the frame renderer draws it.
#pragma once

#include <vector>

#include "core/study/paired_compare.hpp"
#include "render/font.hpp"
#include "scene/scene.hpp"

namespace mm::offscreen {

inline constexpr int kComparePlotWidth = 1100, kComparePlotHeight = 440;  // [px]

void build_compare_plot_scene(const study::PairedComparison& c, const render::Font& font, scene::Scene& out);

}  // namespace mm::offscreen

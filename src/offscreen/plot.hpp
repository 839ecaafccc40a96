// --plot: the run as a chart in the style of the paper's Fig. 8, one block
// of four panels per robot on one time axis: the mode as a step line over
// the levels e, m, p, t (each stretch in its mode's colour); ‖J⁺‖ [1/m]
// with the bound ρ (solid) and the switching threshold ρ' (dashed);
// d(q, Fᶜ) with εᵉ (solid) and εᵉ' (dashed); and |align| [m] with εᵐ' and
// δᵖ (dashed). Every switch is then a crossing of a line in one of them.
// The labels are in the notation of the panel (scene/notation.hpp). Built as a Scene whose world unit is one pixel
// (plot_camera), so the frame renderer draws it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/control/mode.hpp"
#include "core/control/params.hpp"
#include "render/font.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace mm {
class Simulation;
}

namespace mm::offscreen {

inline constexpr int kPlotWidth = 1200;  // [px]
// The chart's height for a run of `robots` robots [px].
int plot_height(int robots);

// Every step of one robot: time, mode, ||J+||, d(q, F^c) and align.
class PlotSeries {
 public:
  void reserve(std::size_t samples);
  void record(const Simulation& sim);

  std::size_t size() const { return t_.size(); }
  double t(std::size_t i) const { return t_[i]; }
  Mode mode(std::size_t i) const { return mode_[i]; }
  double jpinv(std::size_t i) const { return jpinv_[i]; }          // +inf at a singularity
  double d_feas(std::size_t i) const { return d_feas_[i]; }        // [rad or m]
  double abs_align(std::size_t i) const { return abs_align_[i]; }  // [m]

 private:
  std::vector<double> t_;
  std::vector<Mode> mode_;
  std::vector<float> jpinv_, d_feas_, abs_align_;
};

struct PlotInfo {
  std::string title;
  std::vector<ControllerParams> robots;  // each robot's thresholds, as series
  double t_end = 0.0;                    // [s] right end of the time axis
};

// World = pixels from the bottom-left corner.
scene::Camera plot_camera(int width, int height);

// Fills out (cleared first): one block per series (robot), height
// plot_height(series.size()). The font measures the tick labels.
void build_plot_scene(const std::vector<PlotSeries>& series, const PlotInfo& info, const render::Font& font, int width,
                      int height, scene::Scene& out);

}  // namespace mm::offscreen

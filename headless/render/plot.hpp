// --plot: the run as a chart in the style of the paper's Fig. 8. Two panels
// on one time axis: the mode as a step line over the levels e, m, p, t
// (each stretch in its mode's colour), and ||J+|| [1/m] with the switching
// threshold rho' (dashed) and the bound rho (solid). Built as a Scene whose
// world unit is one pixel (plot_camera), so the frame renderer draws it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/control/mode.hpp"
#include "render/font.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace mm {
class Simulation;
}

namespace mm::headless {

inline constexpr int kPlotWidth = 1200, kPlotHeight = 640;  // [px]

// Every step of a run: time, mode and ||J+||.
class PlotSeries {
 public:
  void reserve(std::size_t samples);
  void record(const Simulation& sim);

  std::size_t size() const { return t_.size(); }
  double t(std::size_t i) const { return t_[i]; }
  Mode mode(std::size_t i) const { return mode_[i]; }
  double jpinv(std::size_t i) const { return jpinv_[i]; }  // +inf at a singularity

 private:
  std::vector<double> t_;
  std::vector<Mode> mode_;
  std::vector<float> jpinv_;
};

struct PlotInfo {
  std::string title;
  double rho = 5.0, rho_switch = 4.0;  // [1/m]
  double t_end = 0.0;                  // [s] right end of the time axis
};

// World = pixels from the bottom-left corner.
scene::Camera plot_camera(int width, int height);

// Fills out (cleared first). The font measures the tick labels.
void build_plot_scene(const PlotSeries& series, const PlotInfo& info, const render::Font& font,
                      int width, int height, scene::Scene& out);

}  // namespace mm::headless

// The metric grid (world) and the scale bar (screen, bottom-left).
#pragma once

#include "scene/camera.hpp"
#include "scene/label_writer.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

// Minor grid spacing [m]: the smallest of 10^k x {1, 5} (..., 0.1, 0.5, 1,
// 5, ...) whose lines are at least min_px apart. Consecutive candidates
// differ by x2 or x5, so the lines land between min_px and 5 min_px apart.
// Major lines are every 5 minor ones.
double grid_spacing(double pixels_per_meter, double min_px);
inline constexpr int kMajorEvery = 5;

// Scale bar length [m]: the largest of 10^k x {1, 2, 5} at most max_px long.
double scale_bar_length(double pixels_per_meter, double max_px);
inline constexpr float kScaleBarMaxPx = 160.0f;
inline constexpr float kScaleBarMargin = 16.0f;  // from the left and bottom edges [px]

// Lines over the visible world rectangle, 1 px minor, 2 px major and axes.
void add_grid(const Camera& cam, double min_px, Scene& out);
// The bar (an ink ScreenRect L * pixels_per_meter wide), end ticks, a
// translucent panel and the label "L m" above it.
void add_scale_bar(const Camera& cam, Scene& out, LabelWriter& labels);

}  // namespace mm::scene

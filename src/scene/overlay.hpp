// Screen-space text: the state overlay (top-left) and the mode legend under
// it. Both sit on the left, clear of the panel the window docks on the right.
#pragma once

#include <optional>

#include "core/sim/simulation.hpp"
#include "scene/label_writer.hpp"
#include "scene/scene.hpp"
#include "world/world_snapshot.hpp"

namespace mm::scene {

inline constexpr float kOverlayMargin = 8.0f;     // [px] from the top-left corner
inline constexpr float kOverlayText = kTextSize;  // [px]
inline constexpr float kLegendText = kTextSize;   // [px]

// t, the mode, ||J^+||, d(q, F^c), align and the tracking error, each value
// with its switching thresholds, in red once past the threshold that makes
// the controller leave its mode (>= rho', <= eps^e', |align| <= eps^m');
// with a world, the robot-wall overlap. Returns the bottom of its panel [px].
float add_overlay(const Simulation& sim, const WorldSnapshot* world, Scene& out, LabelWriter& labels);

// The four mode colours with their meanings (the mode table), from y [px]
// down; the current mode marked with ">" on a tinted row, the others muted.
// No current mode (several robots, each with its own): none marked or muted.
void add_legend(std::optional<Mode> current, float y, Scene& out, LabelWriter& labels);

}  // namespace mm::scene

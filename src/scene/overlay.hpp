// Screen-space text: the state overlay (top-left) and the mode legend under
// it. Both sit on the left, clear of the panel the window docks on the right.
#pragma once

#include <optional>

#include "core/sim/simulation.hpp"
#include "scene/label_writer.hpp"
#include "scene/scene.hpp"
#include "core/spec/world_snapshot.hpp"

namespace mm::scene {

inline constexpr float kOverlayMargin = 8.0f;     // [px] from the top-left corner
inline constexpr float kOverlayText = kTextSize;  // [px]
inline constexpr float kLegendText = kTextSize;   // [px]

// The overlay's width [px] from its left edge: the widest line it usually
// has (the d(q, Fᶜ) and align lines with two-decimal values: 38
// characters in the Unicode notation, 44 in ASCII), padded. The camera
// keeps the scene clear of it (scene/camera_fit.hpp).
float overlay_width_px();

// The top-left block that an overlay of `lines` text lines, with the mode
// legend under it when `legend`, covers: its right and bottom edges [px],
// from the same sizes add_overlay and add_legend draw with. The camera
// frames the scene clear of it (scene/camera_fit.hpp).
Vec2 overlay_block_px(int lines, bool legend);
// The overlay's line count in a frame `height` px tall: t, the mode,
// ||J^+||, d(q, F^c), align and the error (t with the mode, and no error,
// when compact), plus the overlap line with a world.
int overlay_lines(int height, bool world);

// t, the mode, ||J^+||, d(q, F^c), align and the tracking error, each value
// with its switching thresholds, in red once past the threshold that makes
// the controller leave its mode (>= rho', <= eps^e', |align| <= eps^m');
// with a world, the robot-wall overlap. Returns the bottom of its panel [px].
// Compact (a frame less than kCompactOverlayHeight px tall, where the full
// overlay and the legend would cover half of it): t and the mode on one
// line, no tracking error, and the caller leaves the legend out.
inline constexpr int kCompactOverlayHeight = 480;
float add_overlay(const Simulation& sim, const WorldSnapshot* world, Scene& out, LabelWriter& labels,
                  bool compact = false);

// The four mode colours with their meanings (the mode table), from y [px]
// down; the current mode marked with ">" on a tinted row, the others muted.
// No current mode (several robots, each with its own): none marked or muted.
void add_legend(std::optional<Mode> current, float y, Scene& out, LabelWriter& labels);

}  // namespace mm::scene

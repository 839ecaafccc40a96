// A camera that frames the robot, its reference and the path.
#pragma once

#include "core/sim/simulation.hpp"
#include "core/spec/world_spec.hpp"
#include "scene/camera.hpp"

namespace mm::scene {

// Zoom limits of fit_camera [px/m]: below 20 a 0.06 m link is about one
// pixel wide; above 400 a 1280 px viewport shows only 3 m.
inline constexpr double kMinPixelsPerMeter = 20.0;
inline constexpr double kMaxPixelsPerMeter = 400.0;

// Frames the chassis and wheels, every joint and the EE, the reference
// point, the set-point and the whole path, padded by 0.3 m and kept 5 % of
// the viewport from each edge, clear of the top-left block that the overlay
// and legend cover (overlay_block_px, scene/overlay.hpp): in the larger of
// the two rectangles that block leaves, the one right of it (full height)
// and the one below it (full width), whichever lets the content be drawn
// larger. Width and height in pixels. surroundings: the robot's props and
// push task, whose prop and goal are framed too, and whose world adds the
// overlay's overlap line (null: none). focus_px, if given, is set to the
// pixel where the content's centre lands: following the robot keeps it there.
Camera fit_camera(const Simulation& sim, int width, int height, const WorldSpec* surroundings = nullptr,
                  Vec2* focus_px = nullptr);
// The same framing of the world box [lo, hi] [m] under an overlay block
// (right and bottom edges [px]).
Camera fit_camera_box(const Vec2& lo, const Vec2& hi, int width, int height, const Vec2& block_px,
                      Vec2* focus_px = nullptr);

}  // namespace mm::scene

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
// the viewport from each edge. The left band of the viewport that the
// overlay and legend cover (overlay_band) is also kept clear unless that
// costs more than 15 % of the zoom (on a 16:9 view of a scene about as
// wide as it is tall the height binds, so it is free). Width and height in
// pixels. surroundings: the robot's props and push task, whose prop and goal
// are framed too (null: none).
inline constexpr double kOverlayBand = 0.28;
// The band's fraction of a viewport width px wide: kOverlayBand, or more in
// a narrow frame, where the overlay's fixed width in pixels
// (overlay_width_px, scene/overlay.hpp) is a larger part of it.
double overlay_band(int width);
Camera fit_camera(const Simulation& sim, int width, int height, const WorldSpec* surroundings = nullptr);
// The same framing of the world box [lo, hi] [m] (cooperative scenes).
Camera fit_camera_box(const Vec2& lo, const Vec2& hi, int width, int height);

}  // namespace mm::scene

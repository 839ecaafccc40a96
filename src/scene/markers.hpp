// What is drawn around the EE: the reference (target crosshair and path),
// the EE trail and the manipulability ellipse.
#pragma once

#include "core/model/kinematics.hpp"
#include "core/spec/world_spec.hpp"
#include "core/path/reference.hpp"
#include "scene/history.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

inline constexpr double kCrosshairHalf = 0.14;  // half length of the crosshair bars [m]
inline constexpr double kCrosshairRing = 0.09;  // ring radius [m]

// Red crosshair (two capsules crossing at p) and ring, Layer::Markers.
void add_target(const Vec2& p, Scene& out);

// A circle as one full Arc; a polyline as 2 px capsules with vertex dots
// (closed when it loops); a lemniscate as short chords. Nothing for a set-point. Layer::Path.
void add_path(const Path& path, Scene& out);

// [push]: the prop's goal as a ring of the push tolerance (at least 4 cm
// across, to be seen) with a small cross, in the prop colour. Layer::Path.
void add_push_goal(const PushSpec& push, Scene& out);

// 2.5 px capsules through the trail points and on to the current EE at
// time now [s], fading with age: alpha 0.9 at the EE down to 0.15 at
// span [s] (the trail's length in time). Segments shorter than 0.1 mm (the
// EE holds still in m and p) are left out. Layer::Trail.
void add_trail(const Ring<TrailPoint>& trail, const Vec2& p_e, double now, double span, Scene& out);

// The ellipse {J u : ||u|| <= 1} at the EE, drawn with semi-axes
// scale * sigma_i: a translucent fill and an outline, Layer::Markers.
void add_manipulability(const Kinematics& k, double scale, Scene& out);

}  // namespace mm::scene

// The Box2D world as the picture shows it: walls (red while the robot
// overlaps them) and props (highlighted while touched or grabbed).
#pragma once

#include "scene/scene.hpp"
#include "core/spec/world_snapshot.hpp"

namespace mm::scene {

inline constexpr double kSegmentWallWidth = 0.05;  // drawn thickness of a segment wall [m]

void add_world(const WorldSnapshot& world, Scene& out);

// Any robot body overlaps a wall at this instant.
bool any_overlap(const WorldSnapshot& world);

}  // namespace mm::scene

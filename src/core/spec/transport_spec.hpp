// Cooperative transport as data: the rigid object several robots carry, its
// pose path and each robot's grasp point on it. A run (spec/run_spec.hpp)
// has one of these when its robots carry an object; the loader is
// coop_loader.hpp ([[robots]], [object] and [object_path]).
#pragma once

#include <vector>

#include "core/path/pose_path.hpp"

namespace mm {

enum class ObjectShape { Box, Polygon };

// The carried object, in its own frame (origin at the path's poses).
struct ObjectSpec {
  ObjectShape shape = ObjectShape::Box;
  Vec2 size = Vec2(1.0, 0.1);  // box: width (along the object's x) x height [m]
  std::vector<Vec2> vertices;  // polygon: counter-clockwise, 3 to 8 [m]
  double mass = 2.0;           // [kg], spread evenly over the shape
  double damping = 2.0;        // floor drag, linear and angular [1/s]
};

struct TransportSpec {
  ObjectSpec object;
  PosePath object_path;      // prepared
  std::vector<Vec2> grasps;  // per robot: its grasp point in the object frame [m]
};

inline constexpr int kMaxCoopRobots = 8;
// How far each EE may start from its grasp point [m].
inline constexpr double kGraspStartTolerance = 1e-4;

}  // namespace mm

// Cooperative transport: several mobile manipulators carrying one rigid
// object, loaded from a file with [[robots]], [object] and [object_path]
// (coop_loader.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/coop/pose_path.hpp"
#include "core/scenario/scenario.hpp"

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

struct CoopRobot {
  // Everything of a single-robot scenario but the reference: its path is a
  // set-point placeholder whose speed is the object path's.
  Scenario scenario;
  Vec2 grasp = Vec2::Zero();  // grasp point in the object frame [m]
};

struct CoopScenario {
  std::string name;
  std::string source;
  std::vector<CoopRobot> robots;  // 2 to kMaxCoopRobots
  ObjectSpec object;
  PosePath object_path;  // prepared
  SimParams sim;         // shared by every robot
};

inline constexpr int kMaxCoopRobots = 8;
// How far each EE may start from its grasp point [m].
inline constexpr double kGraspStartTolerance = 1e-4;

}  // namespace mm

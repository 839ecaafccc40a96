// What the scenario says about the robot's surroundings, for the Box2D
// world and the picture. Plain data: the core runs without them.
#pragma once

#include <string>
#include <vector>

#include "core/model/types.hpp"

namespace mm {

enum class PropShape { Box, Disc };

// A dynamic body the robot can push ([[props]]).
struct PropSpec {
  std::string name;  // optional; [push] names its prop by it
  PropShape shape = PropShape::Box;
  Vec2 size = Vec2(0.3, 0.3);    // box: width x height [m]
  double radius = 0.15;          // disc [m]
  Vec2 position = Vec2::Zero();  // centre, world frame [m]
  double angle = 0.0;            // [rad]
  double density = 1.0;          // [kg/m^2]
  double friction = 0.5;         // Coulomb coefficient against the robot and other props
  double damping = 2.0;          // [1/s] linear and angular: the floor's drag in a top view
};

enum class WallShape { Segment, Box };

// A static obstacle ([[walls]]).
struct WallSpec {
  WallShape shape = WallShape::Segment;
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();  // segment end points [m]
  Vec2 position = Vec2::Zero();                 // box centre [m]
  Vec2 size = Vec2(1.0, 0.1);                   // box width x height [m]
  double angle = 0.0;                           // box [rad]
};

// [push]: the EE pushes one prop to a goal. The core only carries the
// numbers; the task that reads the prop's pose each step and moves the
// EE's target lives above it (src/world/push_task.hpp).
struct PushSpec {
  bool enabled = false;
  int prop = -1;              // index into WorldSpec::props
  Vec2 goal = Vec2::Zero();   // where the prop's centre should end [m], world frame
  double tolerance = 0.05;    // done: centre within this of the goal [m]
  double press = 0.05;        // how far the target sits inside the prop's back face [m]
  double target_speed = 0.3;  // the target moves at most this fast [m/s]
};

// A single robot's surroundings. A robot's own outline is in its RobotSpec
// (spec/robot_spec.hpp).
struct WorldSpec {
  std::vector<PropSpec> props;
  std::vector<WallSpec> walls;
  PushSpec push;
};

}  // namespace mm

// What the Box2D world looks like at one instant, as plain data: the scene
// builder reads this and never a Box2D type.
#pragma once

#include <vector>

#include "core/spec/world_spec.hpp"

namespace mm {

struct PropPose {
  PropShape shape = PropShape::Box;
  Vec2 size = Vec2::Zero();      // box width x height [m]
  double radius = 0.0;           // disc [m]
  Vec2 position = Vec2::Zero();  // world frame [m]
  double angle = 0.0;            // [rad]
  bool grabbed = false;          // held by the mouse joint
  bool touching_robot = false;   // in contact with a robot body this step
};

struct WorldSnapshot {
  std::vector<PropPose> props;
  std::vector<WallSpec> walls;      // static: as in the scenario
  std::vector<bool> wall_hit;       // per wall: a robot body overlaps it now
  bool chassis_hit = false;         // the chassis or a wheel overlaps a wall
  std::vector<bool> link_hit;       // per link: it overlaps a wall
  bool ee_hit = false;              // a hand disc (the EE of a chain) overlaps a wall
  long overlap_steps = 0;           // steps so far with any robot-wall overlap
  bool has_grab = false;            // mouse joint active
  Vec2 grab_target = Vec2::Zero();  // where the mouse pulls [m]
};

}  // namespace mm

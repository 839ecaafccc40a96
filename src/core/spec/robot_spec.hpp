// One robot of a run, as plain data: its kinematic model, where it starts,
// its controller's parameters and its outline. A run (spec/run_spec.hpp)
// holds N >= 1 of them, each with its own reference; a single-robot file
// (spec/scenario.hpp) is one of them with its reference, clock and world.
#pragma once

#include "core/control/params.hpp"
#include "core/model/robot.hpp"
#include "core/model/state.hpp"

namespace mm {

// The robot's outline [m], for the Box2D world and the picture; the
// controller does not read it. The chassis is centred on p_m, length along
// the heading; the two wheels sit on the axle at +-width/2.
struct BodySpec {
  double chassis_length = 0.5;
  double chassis_width = 0.4;
  double wheel_radius = 0.1;
  double wheel_width = 0.05;
  double link_width = 0.06;  // every link is a capsule of this diameter
};

struct RobotSpec {
  Robot robot;    // joints, link lengths, limits, linear constraints, EE tips
  State initial;  // platform pose (world frame) and q0 at t = 0
  ControllerParams controller;
  BodySpec body;
};

}  // namespace mm

// The mutable configuration of the robot (MuJoCo's mjData to Robot's mjModel).
#pragma once

#include "core/model/types.hpp"

namespace mm {

struct State {
  double x = 0.0;      // platform wheel-axle midpoint p_m, world frame [m]
  double y = 0.0;      // [m]
  double theta = 0.0;  // platform heading, world frame [rad], not wrapped
  VecQ q;              // joint values: rad (revolute) or m (prismatic extension)
};

// The control inputs of System 1, held constant over one step.
struct Controls {
  double u_v = 0.0;  // platform forward speed [m/s]
  double u_w = 0.0;  // platform turn rate [rad/s]
  VecQ u_q;          // joint rates [rad/s or m/s]

  static Controls zero(int n) {
    Controls c;
    c.u_q = VecQ::Zero(n);
    return c;
  }
};

}  // namespace mm

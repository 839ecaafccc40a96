// The constant model of a planar mobile manipulator: a unicycle platform
// carrying a serial chain of revolute and prismatic joints (NOTES
// "Conventions"). Nothing here changes during a run; see State for that.
#pragma once

#include <array>
#include <limits>

#include "core/model/types.hpp"

namespace mm {

enum class JointType { Revolute, Prismatic };

struct Joint {
  JointType type = JointType::Revolute;
  // Revolute: link length after the joint [m]. Prismatic: fixed length that
  // adds to the joint's extension q [m].
  double length = 0.0;
  // Box limits [rad or m]; +-infinity when the joint has none.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();

  bool has_min() const { return min > -std::numeric_limits<double>::infinity(); }
  bool has_max() const { return max < std::numeric_limits<double>::infinity(); }
};

struct Robot {
  int n = 0;                             // number of joints, 1..kMaxJoints
  std::array<Joint, kMaxJoints> joints;  // joint 0 is the revolute q1, unconstrained
  // Signed offset d [m] of the first joint along the wheel axle: p_j = p_m + d R e2.
  double joint_offset = 0.0;
  // Optional linear constraints A q <= b (k rows, n columns); k = 0 when absent.
  ConsMat A;
  ConsVec b;

  int num_constraints() const { return static_cast<int>(A.rows()); }
  // Longest possible distance from p_j to the EE [m] (prismatic at max).
  double reach() const;
};

// d(q, F^c): signed distance of q to the complement of the feasible set F
// (box limits and A q <= b). Positive inside F, negative outside, +inf when
// F is unbounded in every direction (no limits at all). Exact for convex F
// because F is an intersection of half-spaces.
double feasible_distance(const Robot& robot, const VecQ& q);

// The smallest distance to any one constraint plane after moving at qdot for
// horizon [s], counting only planes that qdot approaches. Each plane's
// distance is linear in q, so this is exact per plane, unlike extrapolating
// the minimum (whose rate jumps when another plane becomes the closest).
double feasible_distance_ahead(const Robot& robot, const VecQ& q, const VecQ& qdot, double horizon);

}  // namespace mm

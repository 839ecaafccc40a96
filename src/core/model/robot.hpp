// The constant model of a planar mobile manipulator: a unicycle platform
// carrying a kinematic tree of revolute and prismatic joints (a serial
// chain by default; docs/controller.md, "Conventions"). Nothing here changes during a
// run; see State for that.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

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

// The scenario key of joint i (0-based here, as joints[] is): "joints.1" for
// q1. Keys count the joints from 1, as the paper, the panel and the trace
// do (core/io/toml_path.hpp reads them).
inline std::string joint_key(int i) {
  std::string key = "joints.";  // appended: GCC 12 warns (-Wrestrict) at "joints." + to_string
  key += std::to_string(i + 1);
  return key;
}

// parent[i] for a serial chain: each joint sits at the end of the one before.
constexpr std::array<int, kMaxJoints> serial_parents() {
  std::array<int, kMaxJoints> p{};
  for (int i = 0; i < kMaxJoints; ++i) p[i] = i - 1;
  return p;
}

struct Robot {
  int n = 0;                             // number of joints, 1..kMaxJoints
  std::array<Joint, kMaxJoints> joints;  // joint 0 is the revolute q1, unconstrained
  // The tree: joint i sits at the end of link parent[i]; the root, joint 0,
  // sits on the mount p_j (parent -1). Joints are numbered parents first,
  // parent[i] < i (check_tree), so one pass in index order reaches every
  // parent before its children and every joint descends from joint 0.
  std::array<int, kMaxJoints> parent = serial_parents();
  // The operational point (the controlled "EE" p_e) is the mean of the tips
  // (ends of links that no joint sits on) whose bit is set here; 0 means
  // every tip. For a serial chain the only tip is the end of the last link.
  std::uint32_t ee_tips = 0;
  // Derived from parent and ee_tips by build_tree(). While tree.active is
  // false (a serial chain, or build_tree not called) the kinematics take
  // the chain's own path and ignore parent and ee_tips.
  struct TreeWeights {
    bool active = false;
    std::array<double, kMaxJoints> tip{};      // 1/m at each of the m op tips, else 0
    std::array<double, kMaxJoints> subtree{};  // sum of tip[] over joint i's subtree
  } tree;
  // Signed offset d [m] of the first joint along the wheel axle: p_j = p_m + d R e2.
  double joint_offset = 0.0;
  // Optional linear constraints A q <= b (k rows, n columns); k = 0 when absent.
  ConsMat A;
  ConsVec b;

  int num_constraints() const { return static_cast<int>(A.rows()); }
  // Longest possible path from p_j to any tip of the operational point [m]
  // (prismatic at max): bounds ||f||, each column of J and its rate of
  // change per unit of any joint.
  double reach() const;

  bool has_children(int i) const;
  bool is_tip(int i) const { return !has_children(i); }
  // Bit i set: the tip of joint i is averaged into p_e.
  std::uint32_t op_tips() const;
  bool is_op_tip(int i) const { return (op_tips() >> i) & 1u; }
  bool is_serial() const;
};

// Fills robot.tree from parent and ee_tips (after check_tree passed);
// tree.active is false for a serial chain ending in the EE.
void build_tree(Robot& robot);

// A broken tree, for the loader's messages: the joint (0-based) whose
// parent is wrong and the rule, naming joints 1-based as the file does.
struct TreeError {
  int joint = 0;
  std::string message;
};
// Checks parent[0..n): joint 0 is the root on p_j; every other joint names
// an existing joint listed before it, so there is no cycle and everything
// descends from joint 0 (the p mode turns the whole arm about it).
std::optional<TreeError> check_tree(const Robot& robot);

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

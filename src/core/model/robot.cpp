#include "core/model/robot.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace mm {

namespace {

// Longest extent of joint i's link [m] (a prismatic joint at its larger limit).
double max_extent(const Joint& j) {
  return j.type == JointType::Revolute ? j.length : std::abs(j.length) + std::max(std::abs(j.min), std::abs(j.max));
}

std::string joint_name(int i) { return "joint " + std::to_string(i + 1); }

}  // namespace

bool Robot::has_children(int i) const {
  for (int c = i + 1; c < n; ++c) {
    if (parent[c] == i) return true;
  }
  return false;
}

std::uint32_t Robot::op_tips() const {
  if (ee_tips != 0) return ee_tips;
  std::uint32_t tips = 0;
  for (int i = 0; i < n; ++i) {
    if (is_tip(i)) tips |= 1u << i;
  }
  return tips;
}

bool Robot::is_serial() const {
  for (int i = 0; i < n; ++i) {
    if (parent[i] != i - 1) return false;
  }
  return ee_tips == 0 || ee_tips == 1u << (n - 1);
}

double Robot::reach() const {
  // Path lengths from p_j, parents first (parent[i] < i).
  std::array<double, kMaxJoints> to_end{};
  double r = 0.0;
  const std::uint32_t tips = op_tips();
  for (int i = 0; i < n; ++i) {
    to_end[i] = (parent[i] < 0 ? 0.0 : to_end[parent[i]]) + max_extent(joints[i]);
    if ((tips >> i) & 1u) r = std::max(r, to_end[i]);
  }
  return r;
}

void build_tree(Robot& robot) {
  Robot::TreeWeights& t = robot.tree;
  t = {};
  t.active = !robot.is_serial();
  const std::uint32_t tips = robot.op_tips();
  const int m = std::popcount(tips);
  for (int i = 0; i < robot.n; ++i) t.tip[i] = ((tips >> i) & 1u) ? 1.0 / m : 0.0;
  // Children first: every child has a higher index than its parent.
  for (int i = robot.n - 1; i >= 0; --i) {
    t.subtree[i] += t.tip[i];
    if (robot.parent[i] >= 0) t.subtree[robot.parent[i]] += t.subtree[i];
  }
}

std::optional<TreeError> check_tree(const Robot& robot) {
  if (robot.parent[0] != -1) {
    return TreeError{0, "joint 1 is the root and sits on the platform mount; it takes no parent"};
  }
  for (int i = 1; i < robot.n; ++i) {
    const int p = robot.parent[i];
    if (p < 0 || p >= robot.n) {
      return TreeError{i, joint_name(i) + ": parent " + std::to_string(p + 1) +
                              " does not exist (joints are numbered 1 to " + std::to_string(robot.n) +
                              "; only joint 1 sits on the platform)"};
    }
  }
  // A cycle: following the parents from i comes back to i (within n steps).
  for (int i = 1; i < robot.n; ++i) {
    std::string loop = std::to_string(i + 1);
    for (int at = robot.parent[i], steps = 0; at > 0 && steps < robot.n; at = robot.parent[at], ++steps) {
      loop += " -> " + std::to_string(at + 1);
      if (at == i) {
        return TreeError{
            i, joint_name(i) + ": the parents form a cycle (" + loop + "); every joint must descend from joint 1"};
      }
    }
  }
  for (int i = 1; i < robot.n; ++i) {
    if (robot.parent[i] > i) {
      return TreeError{i, joint_name(i) + ": parent " + std::to_string(robot.parent[i] + 1) +
                              " must be listed before it (joints are numbered parents first)"};
    }
  }
  return std::nullopt;
}

double feasible_distance(const Robot& robot, const VecQ& q) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (j.has_min()) d = std::min(d, q[i] - j.min);
    if (j.has_max()) d = std::min(d, j.max - q[i]);
  }
  // Distance to the hyperplane A_k q = b_k, signed positive on the feasible side.
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double norm = robot.A.row(k).stableNorm();
    d = std::min(d, (robot.b[k] - robot.A.row(k).dot(q)) / norm);
  }
  return d;
}

double feasible_distance_ahead(const Robot& robot, const VecQ& q, const VecQ& qdot, double horizon) {
  double d = std::numeric_limits<double>::infinity();
  auto plane = [&](double dist, double rate) { d = std::min(d, dist + std::min(0.0, rate) * horizon); };
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (j.has_min()) plane(q[i] - j.min, qdot[i]);
    if (j.has_max()) plane(j.max - q[i], -qdot[i]);
  }
  for (int k = 0; k < robot.num_constraints(); ++k) {
    const double norm = robot.A.row(k).stableNorm();
    plane((robot.b[k] - robot.A.row(k).dot(q)) / norm, -robot.A.row(k).dot(qdot) / norm);
  }
  return d;
}

}  // namespace mm

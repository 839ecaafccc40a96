#include "core/model/robot.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

double Robot::reach() const {
  double r = 0.0;
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints[i];
    r += j.type == JointType::Revolute ? j.length : std::abs(j.length) + std::max(std::abs(j.min), std::abs(j.max));
  }
  return r;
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

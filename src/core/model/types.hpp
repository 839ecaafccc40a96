// Fixed-capacity Eigen types used on the hot path: storage lives inline, so
// resizing up to the capacity never touches the heap.
#pragma once

#include <Eigen/Core>

namespace mm {

inline constexpr int kMaxJoints = 8;        // longest supported chain
inline constexpr int kMaxConstraints = 16;  // rows of A q <= b

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
// Joint-space vector (n <= kMaxJoints): rad for revolute, m for prismatic.
using VecQ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
// 2 x n manipulator Jacobian d p_e / d q, world frame.
using Jac = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxJoints>;
// k x n constraint matrix and k-vector of A q <= b.
using ConsMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxConstraints, kMaxJoints>;
using ConsVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;

// S = [[0,-1],[1,0]]: rotation by +90 degrees, S v = (-v.y, v.x).
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

// Rotates d by a small angle a (|a| <= kSmallAngle [rad]) with the series of
// cos and sin to a^5: the first omitted term, a^6 / 720, is below 2e-15 at
// the limit and below rounding for the angles of one step. Cheaper than
// sin and cos, which dominate a step's cost otherwise.
inline constexpr double kSmallAngle = 1e-2;
inline Vec2 rotate_small(const Vec2& d, double a) {
  // Multiplications by the reciprocals: a division would cost more than
  // the whole series.
  const double a2 = a * a;
  const double c = 1.0 - a2 * 0.5 * (1.0 - a2 * (1.0 / 12.0));
  const double s = a * (1.0 - a2 * (1.0 / 6.0) * (1.0 - a2 * (1.0 / 20.0)));
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

}  // namespace mm

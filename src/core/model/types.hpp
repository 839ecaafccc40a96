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
using ConsMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                              kMaxConstraints, kMaxJoints>;
using ConsVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;

// S = [[0,-1],[1,0]]: rotation by +90 degrees, S v = (-v.y, v.x).
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace mm

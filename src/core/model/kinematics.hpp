// Forward kinematics and the per-state quantities the controller switches on.
#pragma once

#include <array>

#include "core/model/robot.hpp"
#include "core/model/state.hpp"

namespace mm {

struct Kinematics {
  // points[i] is the position of joint i (world, m); points[n] is the EE p_e.
  std::array<Vec2, kMaxJoints + 1> points;
  // Absolute heading of link i after joint i [rad], world frame.
  std::array<double, kMaxJoints> link_heading;
  Vec2 p_m;        // platform axle midpoint [m]
  Vec2 p_j;        // first joint [m]
  Vec2 p_e;        // end-effector [m]
  Vec2 p_em;       // p_e - p_m [m]
  Vec2 f;          // p_e - p_j = f(q) rotated to world [m]
  Vec2 heading;    // R e1 (unit)
  Vec2 lateral;    // R e2 (unit)
  Jac J;           // d p_e / d q, world frame, 2 x n
  Mat2 JJt;        // J J^T [m^2]
  double sigma_min_sq = 0.0;  // smallest eigenvalue of J J^T
  double jpinv = 0.0;         // ||J^+|| = 1 / sigma_min, +inf at a singularity
  double d_feas = 0.0;        // d(q, F^c)
  double align = 0.0;         // <R e1, p_em> [m], conditions (17) and (21)
  double f_norm = 0.0;        // ||f|| [m]
};

void compute_kinematics(const Robot& robot, const State& state, Kinematics& out);

// Smallest eigenvalue of a symmetric 2x2 PSD matrix, computed without
// cancellation when it is tiny: lambda_min = det / lambda_max.
double min_eigenvalue_sym2(const Mat2& m);

}  // namespace mm

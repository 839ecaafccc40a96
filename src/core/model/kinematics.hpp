// Forward kinematics and the per-state quantities the controller switches on.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "core/model/robot.hpp"
#include "core/model/state.hpp"

namespace mm {

struct Kinematics {
  // points[i] is the position of joint i (world, m), the end of link
  // parent[i] (p_j for the root); points[n] is the operational point p_e.
  std::array<Vec2, kMaxJoints + 1> points;
  // End of link i [m]: where its children sit; a tip if it has none. In a
  // serial chain link_end[i] = points[i + 1].
  std::array<Vec2, kMaxJoints> link_end;
  // Unit direction of link i after joint i, world frame (the prismatic
  // axis for a prismatic joint).
  std::array<Vec2, kMaxJoints> link_dir;
  Vec2 p_m;      // platform axle midpoint [m]
  Vec2 p_j;      // first joint [m]
  Vec2 p_e;      // operational point ("EE"): mean of the robot's op tips [m]
  Vec2 p_em;     // p_e - p_m [m]
  Vec2 f;        // p_e - p_j = f(q) rotated to world [m]
  Vec2 heading;  // R e1 (unit)
  Vec2 lateral;  // R e2 (unit)
  // d p_e / d q, world frame, 2 x n: column j averages, over the op tips
  // that descend from joint j, that joint's effect on the tip.
  Jac J;
  Mat2 JJt;                   // J J^T [m^2]
  double sigma_min_sq = 0.0;  // smallest eigenvalue of J J^T [m^2]
  double d_feas = 0.0;        // d(q, F^c)
  double align = 0.0;         // <R e1, p_em> [m], conditions (17) and (21)

  // ||J^+|| = 1 / sigma_min [1/m], +inf at a singularity. Computed on demand:
  // the switching compares sigma_min^2 instead, which saves a square root
  // and a division on every step.
  double jpinv() const {
    return sigma_min_sq > 0.0 ? 1.0 / std::sqrt(sigma_min_sq) : std::numeric_limits<double>::infinity();
  }
  double f_norm() const { return f.norm(); }  // ||f|| [m]
};

void compute_kinematics(const Robot& robot, const State& state, Kinematics& out);

// The same quantities at `to`, a state close to `from` whose kinematics
// `at_from` are known: the headings are rotated from those of `from` by a
// short series instead of fresh sines and cosines. It agrees with
// compute_kinematics(to) to rounding (see rotate_small) and falls back to
// it for rotations over kSmallAngle. The sim
// uses it for the midpoint half a step ahead.
//
// With Scope::Laws it skips sigma_min_sq and d_feas (set to NaN), which the
// mode laws do not read; the midpoint evaluation saves a square root, a
// division and the constraint loop that way.
enum class Scope { All, Laws };
void compute_kinematics_near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to,
                             Kinematics& out, Scope scope = Scope::All);

// sigma_min^2 of J at `to` (the smallest eigenvalue of J J^T), bit for bit
// what compute_kinematics_near(robot, from, at_from, to, k) then
// min_eigenvalue_sym2(k.JJt) give, without storing the rest. The e-law
// guard's secant needs nothing else at its point a short step ahead.
double sigma_min_sq_near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to);

// Smallest eigenvalue of a symmetric 2x2 PSD matrix, computed without
// cancellation when it is tiny: lambda_min = det / lambda_max.
double min_eigenvalue_sym2(const Mat2& m);

}  // namespace mm

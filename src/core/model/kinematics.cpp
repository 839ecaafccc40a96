#include "core/model/kinematics.hpp"

#include <cmath>
#include <limits>

namespace mm {

double min_eigenvalue_sym2(const Mat2& m) {
  const double a = m(0, 0), b = m(0, 1), c = m(1, 1);
  const double half_tr = 0.5 * (a + c);
  const double det = a * c - b * b;
  const double disc = std::sqrt(std::max(0.0, 0.25 * (a - c) * (a - c) + b * b));
  const double lmax = half_tr + disc;
  if (lmax <= 0.0) return 0.0;
  return std::max(0.0, det / lmax);
}

void compute_kinematics(const Robot& robot, const State& s, Kinematics& k) {
  const int n = robot.n;
  const double ct = std::cos(s.theta), st = std::sin(s.theta);
  k.heading = {ct, st};
  k.lateral = {-st, ct};
  k.p_m = {s.x, s.y};
  k.p_j = k.p_m + robot.joint_offset * k.lateral;

  // Chain: a revolute joint turns the heading by q_i, then its link extends
  // length_i; a prismatic joint extends length_i + q_i along the heading.
  Vec2 p = k.p_j;
  double phi = s.theta;
  std::array<Vec2, kMaxJoints> axis;  // prismatic direction, world frame
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    k.points[i] = p;
    double ext = j.length;
    if (j.type == JointType::Revolute) {
      phi += s.q[i];
    } else {
      ext += s.q[i];
    }
    const Vec2 dir(std::cos(phi), std::sin(phi));
    axis[i] = dir;
    k.link_heading[i] = phi;
    p += ext * dir;
  }
  k.points[n] = p;
  k.p_e = p;
  k.p_em = p - k.p_m;
  k.f = p - k.p_j;

  // Column i: a revolute joint swings the rest of the chain about points[i]
  // (S (p_e - p_i)); a prismatic joint slides it along its axis.
  k.J.resize(2, n);
  for (int i = 0; i < n; ++i) {
    if (robot.joints[i].type == JointType::Revolute) {
      k.J.col(i) = perp(p - k.points[i]);
    } else {
      k.J.col(i) = axis[i];
    }
  }
  k.JJt.noalias() = k.J * k.J.transpose();
  k.sigma_min_sq = min_eigenvalue_sym2(k.JJt);
  k.jpinv = k.sigma_min_sq > 0.0 ? 1.0 / std::sqrt(k.sigma_min_sq)
                                 : std::numeric_limits<double>::infinity();
  k.d_feas = feasible_distance(robot, s.q);
  k.align = k.heading.dot(k.p_em);
  k.f_norm = k.f.norm();
}

}  // namespace mm

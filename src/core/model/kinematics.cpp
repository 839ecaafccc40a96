#include "core/model/kinematics.hpp"

#include <cmath>
#include <cstdint>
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

namespace {

// Everything after the trigonometry: joint points, J, J J^T and the scalars.
// Needs k.heading, k.lateral, k.p_m and k.link_dir[0..n).
void finish_tree(const Robot& robot, const VecQ& q, Kinematics& k, Scope scope) {
  const int n = robot.n;
  k.p_j = k.p_m + robot.joint_offset * k.lateral;

  // Parents first: joint i sits at the end of its parent's link; a revolute
  // link extends length_i along its direction, a prismatic one length_i + q_i.
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    const int parent = robot.parent[i];
    const Vec2 origin = parent < 0 ? k.p_j : k.link_end[parent];
    const double ext = j.type == JointType::Revolute ? j.length : j.length + q[i];
    k.points[i] = origin;
    k.link_end[i] = {origin.x() + ext * k.link_dir[i].x(), origin.y() + ext * k.link_dir[i].y()};
  }

  // Children first: tip_sum[i] sums the op tips in joint i's subtree and
  // tip_count[i] counts them, so that p_e = tip_sum[0] / tip_count[0]. A
  // joint's children have higher indices, so they are all done when it is.
  std::array<Vec2, kMaxJoints> tip_sum;
  std::array<double, kMaxJoints> tip_count;
  std::uint32_t has_child = 0;
  for (int i = n - 1; i >= 0; --i) {
    const bool op = robot.ee_tips != 0 ? ((robot.ee_tips >> i) & 1u) != 0 : ((has_child >> i) & 1u) == 0;
    if (!((has_child >> i) & 1u)) {
      tip_sum[i] = op ? k.link_end[i] : Vec2::Zero();
      tip_count[i] = op ? 1.0 : 0.0;
    } else if (op) {  // an inner joint's end listed in ee_tips (the loader allows only tips)
      tip_sum[i] += k.link_end[i];
      tip_count[i] += 1.0;
    }
    const int parent = robot.parent[i];
    if (parent < 0) continue;
    if ((has_child >> parent) & 1u) {
      tip_sum[parent] += tip_sum[i];
      tip_count[parent] += tip_count[i];
    } else {
      tip_sum[parent] = tip_sum[i];
      tip_count[parent] = tip_count[i];
      has_child |= 1u << parent;
    }
  }
  const double inv_m = 1.0 / tip_count[0];
  const double px = tip_sum[0].x() * inv_m, py = tip_sum[0].y() * inv_m;
  k.points[n] = {px, py};
  k.p_e = {px, py};
  k.p_em = k.p_e - k.p_m;
  k.f = k.p_e - k.p_j;

  // Column i, summed over the op tips t below joint i with weight 1/m: a
  // revolute joint swings each about points[i] (S (p_t - p_i)); a prismatic
  // joint slides each along its axis. J J^T is summed column by column
  // (2 x 2, symmetric).
  k.J.resize(2, n);
  double a = 0.0, b = 0.0, c = 0.0;
  for (int i = 0; i < n; ++i) {
    double jx, jy;
    if (robot.joints[i].type == JointType::Revolute) {
      jx = -(tip_sum[i].y() - tip_count[i] * k.points[i].y()) * inv_m;
      jy = (tip_sum[i].x() - tip_count[i] * k.points[i].x()) * inv_m;
    } else {
      jx = tip_count[i] * inv_m * k.link_dir[i].x();
      jy = tip_count[i] * inv_m * k.link_dir[i].y();
    }
    k.J(0, i) = jx;
    k.J(1, i) = jy;
    a += jx * jx;
    b += jx * jy;
    c += jy * jy;
  }
  k.JJt << a, b, b, c;
  k.align = k.heading.dot(k.p_em);
  if (scope == Scope::Laws) {
    k.sigma_min_sq = k.d_feas = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  k.sigma_min_sq = min_eigenvalue_sym2(k.JJt);
  k.d_feas = feasible_distance(robot, q);
}

}  // namespace

void compute_kinematics(const Robot& robot, const State& s, Kinematics& k) {
  double st, ct;
  ::sincos(s.theta, &st, &ct);
  k.heading = {ct, st};
  k.lateral = {-st, ct};
  k.p_m = {s.x, s.y};
  // World angle of each link [rad]: its parent's (the heading for the
  // root) plus q_i for a revolute joint.
  std::array<double, kMaxJoints> phi{};
  for (int i = 0; i < robot.n; ++i) {
    const int parent = robot.parent[i];
    const double base = parent < 0 ? s.theta : phi[parent];
    if (robot.joints[i].type == JointType::Revolute) {
      phi[i] = base + s.q[i];
      double sp, cp;
      ::sincos(phi[i], &sp, &cp);
      k.link_dir[i] = {cp, sp};
    } else {
      phi[i] = base;
      k.link_dir[i] = parent < 0 ? k.heading : k.link_dir[parent];
    }
  }
  finish_tree(robot, s.q, k, Scope::All);
}

void compute_kinematics_near(const Robot& robot, const State& from, const Kinematics& at_from,
                             const State& to, Kinematics& k, Scope scope) {
  // Rotation of each link: the platform's turn plus the revolute joints'
  // on its path from the root.
  const double platform_turn = to.theta - from.theta;
  std::array<double, kMaxJoints> link_turn{};
  bool small = std::abs(platform_turn) <= kSmallAngle;
  for (int i = 0; i < robot.n; ++i) {
    const int parent = robot.parent[i];
    double turn = parent < 0 ? platform_turn : link_turn[parent];
    if (robot.joints[i].type == JointType::Revolute) turn += to.q[i] - from.q[i];
    link_turn[i] = turn;
    small = small && std::abs(turn) <= kSmallAngle;
  }
  if (!small) {
    compute_kinematics(robot, to, k);
    return;
  }
  k.heading = rotate_small(at_from.heading, to.theta - from.theta);
  k.lateral = perp(k.heading);
  k.p_m = {to.x, to.y};
  for (int i = 0; i < robot.n; ++i) k.link_dir[i] = rotate_small(at_from.link_dir[i], link_turn[i]);
  finish_tree(robot, to.q, k, scope);
}

}  // namespace mm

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

namespace {

// Everything after the trigonometry: joint points, J, J J^T and the scalars.
// Needs k.heading, k.lateral, k.p_m and k.link_dir[0..n).
void finish_chain(const Robot& robot, const VecQ& q, Kinematics& k, Scope scope) {
  const int n = robot.n;
  k.p_j = k.p_m + robot.joint_offset * k.lateral;

  // Chain: a revolute joint turns the heading by q_i, then its link extends
  // length_i; a prismatic joint extends length_i + q_i along the heading.
  double px = k.p_j.x(), py = k.p_j.y();
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    k.points[i] = {px, py};
    const double ext = j.type == JointType::Revolute ? j.length : j.length + q[i];
    px += ext * k.link_dir[i].x();
    py += ext * k.link_dir[i].y();
  }
  k.points[n] = {px, py};
  k.p_e = {px, py};
  k.p_em = k.p_e - k.p_m;
  k.f = k.p_e - k.p_j;

  // Column i: a revolute joint swings the rest of the chain about points[i]
  // (S (p_e - p_i)); a prismatic joint slides it along its axis. J J^T is
  // summed column by column (2 x 2, symmetric).
  k.J.resize(2, n);
  double a = 0.0, b = 0.0, c = 0.0;
  for (int i = 0; i < n; ++i) {
    double jx, jy;
    if (robot.joints[i].type == JointType::Revolute) {
      jx = -(py - k.points[i].y());
      jy = px - k.points[i].x();
    } else {
      jx = k.link_dir[i].x();
      jy = k.link_dir[i].y();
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
  double phi = s.theta;
  Vec2 dir = k.heading;
  for (int i = 0; i < robot.n; ++i) {
    if (robot.joints[i].type == JointType::Revolute) {
      phi += s.q[i];
      double sp, cp;
      ::sincos(phi, &sp, &cp);
      dir = {cp, sp};
    }
    k.link_dir[i] = dir;
  }
  finish_chain(robot, s.q, k, Scope::All);
}

void compute_kinematics_near(const Robot& robot, const State& from, const Kinematics& at_from,
                             const State& to, Kinematics& k, Scope scope) {
  // Rotation of each link: the platform's turn plus the revolute joints' up to it.
  double turn = to.theta - from.theta;
  std::array<double, kMaxJoints> link_turn;
  bool small = std::abs(turn) <= kSmallAngle;
  for (int i = 0; i < robot.n; ++i) {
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
  finish_chain(robot, to.q, k, scope);
}

}  // namespace mm

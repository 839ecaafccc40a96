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

// The scalars from J J^T = [[a, b], [b, c]] and q.
void finish_scalars(const Robot& robot, const VecQ& q, double a, double b, double c, Kinematics& k, Scope scope) {
  k.JJt << a, b, b, c;
  k.align = k.heading.dot(k.p_em);
  if (scope == Scope::Laws) {
    k.sigma_min_sq = k.d_feas = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  k.sigma_min_sq = min_eigenvalue_sym2(k.JJt);
  // Within a factor 1e-6 of a singularity a c - b^2 has lost most of its
  // digits to cancellation (at sigma_min^2 / lambda_max ~ 1e-16 all of
  // them: ||J^+|| came out as 2^28 for an arm on f = 0). det J J^T is also
  // the sum of the squared 2x2 minors of J (Cauchy-Binet), which does not
  // cancel. Only near-singular states take this branch, which e never
  // reaches (||J^+|| <= rho there).
  if (k.sigma_min_sq < 1e-6 * (a + c)) {
    double det = 0.0;
    for (int i = 0; i < k.J.cols(); ++i) {
      for (int j = i + 1; j < k.J.cols(); ++j) {
        const double minor = k.J(0, i) * k.J(1, j) - k.J(1, i) * k.J(0, j);
        det += minor * minor;
      }
    }
    const double lmax = a + c - k.sigma_min_sq;
    k.sigma_min_sq = lmax > 0.0 ? det / lmax : 0.0;
  }
  k.d_feas = feasible_distance(robot, q);
}

// Column of J for joint `type` of a chain at `point` with link direction
// `dir`, the tip at (px, py): a revolute joint swings the rest of the chain
// about its point (S (p_e - p_i)); a prismatic joint slides it along its
// axis. One function for J and for the guard's J J^T ahead.
inline void chain_column(JointType type, const Vec2& dir, const Vec2& point, double px, double py, double& jx,
                         double& jy) {
  if (type == JointType::Revolute) {
    jx = -(py - point.y());
    jy = px - point.x();
  } else {
    jx = dir.x();
    jy = dir.y();
  }
}

// Everything after the trigonometry for a serial chain: joint points, J,
// J J^T and the scalars. Needs k.heading, k.lateral, k.p_m and
// k.link_dir[0..n). N > 0: the joint count as a constant (robot.n == N),
// so that the loops unroll and no vector prologue runs for a short chain;
// N = 0: robot.n at run time. The arithmetic is the same either way.
template <int N>
void finish_chain(const Robot& robot, const VecQ& q, Kinematics& k, Scope scope) {
  const int n = N > 0 ? N : robot.n;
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
    k.link_end[i] = {px, py};
  }
  k.points[n] = {px, py};
  k.p_e = {px, py};
  k.p_em = k.p_e - k.p_m;
  k.f = k.p_e - k.p_j;

  // Column i (chain_column); J J^T is summed column by column (2 x 2,
  // symmetric).
  k.J.resize(2, n);
  double a = 0.0, b = 0.0, c = 0.0;
  for (int i = 0; i < n; ++i) {
    double jx, jy;
    chain_column(robot.joints[i].type, k.link_dir[i], k.points[i], px, py, jx, jy);
    k.J(0, i) = jx;
    k.J(1, i) = jy;
    a += jx * jx;
    b += jx * jy;
    c += jy * jy;
  }
  finish_scalars(robot, q, a, b, c, k, scope);
}

// The same for a tree (robot.tree.active), with w_t = tree.tip[t] the
// weight of tip t in p_e = sum_t w_t p_t and W_i = tree.subtree[i].
void finish_tree(const Robot& robot, const VecQ& q, Kinematics& k, Scope scope) {
  const int n = robot.n;
  const Robot::TreeWeights& w = robot.tree;
  k.p_j = k.p_m + robot.joint_offset * k.lateral;

  // Parents first: joint i sits at the end of its parent's link; a revolute
  // link extends length_i along its direction, a prismatic one length_i + q_i.
  // tip_sum[i] starts as w_i p_i for the tip of link i.
  std::array<Vec2, kMaxJoints> tip_sum;
  tip_sum.fill(Vec2::Zero());  // every entry is set below; this tells the compiler so
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    const int parent = robot.parent[i];
    const Vec2 origin = parent < 0 ? k.p_j : k.link_end[parent];
    const double ext = j.type == JointType::Revolute ? j.length : j.length + q[i];
    k.points[i] = origin;
    k.link_end[i] = origin + ext * k.link_dir[i];
    tip_sum[i] = w.tip[i] * k.link_end[i];
  }
  // Children first: tip_sum[i] becomes sum of w_t p_t over the tips below
  // joint i, so tip_sum[0] = p_e.
  for (int i = n - 1; i > 0; --i) tip_sum[robot.parent[i]] += tip_sum[i];
  k.p_e = tip_sum[0];
  k.points[n] = k.p_e;
  k.p_em = k.p_e - k.p_m;
  k.f = k.p_e - k.p_j;

  // Column i = sum over the tips t below joint i of w_t times that tip's
  // column in its own chain: S (p_t - p_i) for a revolute joint, the axis
  // for a prismatic one; summed, S (tip_sum[i] - W_i p_i) and W_i axis.
  k.J.resize(2, n);
  double a = 0.0, b = 0.0, c = 0.0;
  for (int i = 0; i < n; ++i) {
    Vec2 col;
    if (robot.joints[i].type == JointType::Revolute) {
      col = perp(tip_sum[i] - w.subtree[i] * k.points[i]);
    } else {
      col = w.subtree[i] * k.link_dir[i];
    }
    k.J.col(i) = col;
    a += col.x() * col.x();
    b += col.x() * col.y();
    c += col.y() * col.y();
  }
  finish_scalars(robot, q, a, b, c, k, scope);
}

// The joint link i sits on: parent[i] in a tree; in a chain the compiler
// sees i - 1, which keeps the loops below as tight as a chain's own.
template <bool kTree>
int parent_of(const Robot& robot, int i) {
  return kTree ? robot.parent[i] : i - 1;
}

// The number of joints: N when it is a constant (a chain dispatched by
// with_joint_count), else robot.n.
template <int N>
int joint_count(const Robot& robot) {
  return N > 0 ? N : robot.n;
}

// World direction of each link: its parent's angle (the heading for the
// root) plus q_i for a revolute joint. Needs k.heading.
template <bool kTree, int N>
void link_directions(const Robot& robot, const State& s, Kinematics& k) {
  std::array<double, kMaxJoints> phi{};  // link angles [rad]
  for (int i = 0; i < joint_count<N>(robot); ++i) {
    const int parent = parent_of<kTree>(robot, i);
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
}

// Rotation of each link from `from` to `to` [rad]: the platform's turn plus
// the revolute joints' on its path from the root. True when every one is
// within the rotation series' range.
template <bool kTree, int N>
bool link_turns(const Robot& robot, const State& from, const State& to, std::array<double, kMaxJoints>& link_turn) {
  const double platform_turn = to.theta - from.theta;
  bool small = std::abs(platform_turn) <= kSmallAngle;
  for (int i = 0; i < joint_count<N>(robot); ++i) {
    const int parent = parent_of<kTree>(robot, i);
    double turn = parent < 0 ? platform_turn : link_turn[parent];
    if (robot.joints[i].type == JointType::Revolute) turn += to.q[i] - from.q[i];
    link_turn[i] = turn;
    small = small && std::abs(turn) <= kSmallAngle;
  }
  return small;
}

// From scratch: a sine and a cosine per revolute link.
template <bool kTree, int N>
void fresh(const Robot& robot, const State& s, Kinematics& k) {
  double st, ct;
  ::sincos(s.theta, &st, &ct);
  k.heading = {ct, st};
  k.lateral = {-st, ct};
  k.p_m = {s.x, s.y};
  link_directions<kTree, N>(robot, s, k);
  if constexpr (kTree) {
    finish_tree(robot, s.q, k, Scope::All);
  } else {
    finish_chain<N>(robot, s.q, k, Scope::All);
  }
}

// Near `from`: the headings by the rotation series, or from scratch when a
// link turns too far for it.
template <bool kTree, int N>
void near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to, Kinematics& k,
          Scope scope) {
  std::array<double, kMaxJoints> link_turn{};
  if (!link_turns<kTree, N>(robot, from, to, link_turn)) {
    fresh<kTree, N>(robot, to, k);
    return;
  }
  k.heading = rotate_small(at_from.heading, to.theta - from.theta);
  k.lateral = perp(k.heading);
  k.p_m = {to.x, to.y};
  for (int i = 0; i < joint_count<N>(robot); ++i) k.link_dir[i] = rotate_small(at_from.link_dir[i], link_turn[i]);
  if constexpr (kTree) {
    finish_tree(robot, to.q, k, scope);
  } else {
    finish_chain<N>(robot, to.q, k, scope);
  }
}

// sigma_min^2 at `to` for a chain whose every link turns within the
// rotation series' range: the same operations as near() and finish_chain()
// in the same order, with the points and columns kept in registers.
template <int N>
double chain_sigma_min_sq_near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to,
                               const std::array<double, kMaxJoints>& link_turn) {
  const int n = joint_count<N>(robot);
  const Vec2 heading = rotate_small(at_from.heading, to.theta - from.theta);
  const Vec2 lateral = perp(heading);
  const Vec2 p_m{to.x, to.y};
  const Vec2 p_j = p_m + robot.joint_offset * lateral;
  std::array<Vec2, kMaxJoints> dir;
  std::array<Vec2, kMaxJoints> point;
  double px = p_j.x(), py = p_j.y();
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    dir[i] = rotate_small(at_from.link_dir[i], link_turn[i]);
    point[i] = {px, py};
    const double ext = j.type == JointType::Revolute ? j.length : j.length + to.q[i];
    px += ext * dir[i].x();
    py += ext * dir[i].y();
  }
  double a = 0.0, b = 0.0, c = 0.0;
  for (int i = 0; i < n; ++i) {
    double jx, jy;
    chain_column(robot.joints[i].type, dir[i], point[i], px, py, jx, jy);
    a += jx * jx;
    b += jx * jy;
    c += jy * jy;
  }
  Mat2 jjt;
  jjt << a, b, b, c;
  return min_eigenvalue_sym2(jjt);
}

// Calls f.template operator()<kTree, N>(): a chain with the joint count as
// a constant N (1 .. kMaxJoints), a tree (or anything else) with N = 0.
template <class F>
void with_joint_count(const Robot& robot, F&& f) {
  if (robot.tree.active) {
    f.template operator()<true, 0>();
    return;
  }
  static_assert(kMaxJoints == 8, "one case per joint count");
  switch (robot.n) {
    case 1:
      f.template operator()<false, 1>();
      return;
    case 2:
      f.template operator()<false, 2>();
      return;
    case 3:
      f.template operator()<false, 3>();
      return;
    case 4:
      f.template operator()<false, 4>();
      return;
    case 5:
      f.template operator()<false, 5>();
      return;
    case 6:
      f.template operator()<false, 6>();
      return;
    case 7:
      f.template operator()<false, 7>();
      return;
    case 8:
      f.template operator()<false, 8>();
      return;
    default:
      f.template operator()<false, 0>();
      return;
  }
}

}  // namespace

void compute_kinematics(const Robot& robot, const State& s, Kinematics& k) {
  with_joint_count(robot, [&]<bool kTree, int N>() { fresh<kTree, N>(robot, s, k); });
}

void compute_kinematics_near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to,
                             Kinematics& k, Scope scope) {
  with_joint_count(robot, [&]<bool kTree, int N>() { near<kTree, N>(robot, from, at_from, to, k, scope); });
}

double sigma_min_sq_near(const Robot& robot, const State& from, const Kinematics& at_from, const State& to) {
  double out = 0.0;
  with_joint_count(robot, [&]<bool kTree, int N>() {
    std::array<double, kMaxJoints> link_turn{};
    if (!kTree && link_turns<false, N>(robot, from, to, link_turn)) {
      out = chain_sigma_min_sq_near<N>(robot, from, at_from, to, link_turn);
      return;
    }
    // A tree, or a turn past the series: the whole evaluation.
    Kinematics k;
    near<kTree, N>(robot, from, at_from, to, k, Scope::Laws);
    out = min_eigenvalue_sym2(k.JJt);
  });
  return out;
}

}  // namespace mm

#include "core/control/e_guard.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mm {

double barrier_factor(double margin, double rate, double horizon, double eta) {
  // (m+ + eta) / (T r- + eta): continuous in margin and rate everywhere,
  // also below the barrier (m < 0), where m+ / (T r-) would jump from 0 to
  // 1 as the rate changes sign; >= 1 for a quantity moving away. With
  // den > 0, num >= den means num / den >= 1, so the factor is 1 without
  // the division (the usual case: most planes are not approached).
  const double num = std::max(0.0, margin) + eta;
  const double den = horizon * std::max(0.0, -rate) + eta;
  if (den > 0.0 && num >= den) return 1.0;
  return std::min(1.0, num / den);
}

double guard_sigma_sq_bound(const ControllerParams& p) {
  const double hard = 1.0 / (p.rho * p.rho), sw = 1.0 / (p.rho_switch * p.rho_switch);
  return hard + kGuardFraction * (sw - hard);
}

double guard_distance_bound(const ControllerParams& p) { return p.eps_e + kGuardFraction * (p.eps_e_switch - p.eps_e); }

GuardBounds guard_bounds(const ControllerParams& p) {
  // Each eta is a hundredth of the gap between its hard bound and its
  // switching threshold.
  GuardBounds g;
  g.distance = guard_distance_bound(p);
  g.eta_d = kGuardSoftening * (p.eps_e_switch - p.eps_e);
  g.sigma_sq = guard_sigma_sq_bound(p);
  g.eta_s = kGuardSoftening * (1.0 / (p.rho_switch * p.rho_switch) - 1.0 / (p.rho * p.rho));
  return g;
}

namespace {

// sigma_sq_drop_bound for n = N joints (N > 0: a constant, so that the two
// loops unroll; N = 0: robot.n at run time).
template <int N>
double drop_bound(const Robot& robot, const VecQ& q, const VecQ& q_to, double sigma_min_sq) {
  // Link i turns by at most phi_i = sum of |dq_j| over the revolute joints
  // j <= i [rad], so its direction moves by at most phi_i (a chord is no
  // longer than its arc), and its vector ext_i dir_i by at most
  // |ext_i| phi_i + |d ext_i| [m]. Column j is S (p_e - p_j), the sum of
  // those vectors for i >= j, or dir_j for a prismatic joint; with each
  // column's bound c_j, ||dJ||_2 <= ||dJ||_F <= sqrt(sum c_j^2) [m].
  const int n = N > 0 ? N : robot.n;
  std::array<double, kMaxJoints> phi{};
  std::array<double, kMaxJoints> link_move{};
  double turn = 0.0;
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    const double dq = std::abs(q_to[i] - q[i]);
    if (j.type == JointType::Revolute) {
      turn += dq;
      link_move[i] = std::abs(j.length) * turn;
    } else {
      link_move[i] = std::abs(j.length + q[i]) * turn + dq;
    }
    phi[i] = turn;
  }
  double tail = 0.0, sum_sq = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    tail += link_move[i];
    const double c = robot.joints[i].type == JointType::Revolute ? tail : phi[i];
    sum_sq += c * c;
  }
  // Weyl's inequality for singular values: sigma_min(J') >= sigma_min - d
  // with d = ||dJ||_2, so sigma_min^2 - sigma_min'^2 <= 2 sigma_min d - d^2
  // while d < sigma_min; past that the drop is at most sigma_min^2 <=
  // sigma_min d. 2 sigma_min d covers both.
  return 2.0 * std::sqrt(sigma_min_sq) * std::sqrt(sum_sq);
}

}  // namespace

double sigma_sq_drop_bound(const Robot& robot, const VecQ& q, const VecQ& q_to, double sigma_min_sq) {
  static_assert(kMaxJoints == 8, "one case per joint count");
  switch (robot.n) {
    case 2:
      return drop_bound<2>(robot, q, q_to, sigma_min_sq);
    case 3:
      return drop_bound<3>(robot, q, q_to, sigma_min_sq);
    case 4:
      return drop_bound<4>(robot, q, q_to, sigma_min_sq);
    case 5:
      return drop_bound<5>(robot, q, q_to, sigma_min_sq);
    case 6:
      return drop_bound<6>(robot, q, q_to, sigma_min_sq);
    default:
      return drop_bound<0>(robot, q, q_to, sigma_min_sq);
  }
}

double e_guard_scale(const Robot& robot, const ControllerParams& p, const State& s, const Kinematics& k,
                     const VecQ& u_q, double horizon) {
  return e_guard_scale(robot, guard_bounds(p), s, k, u_q, horizon);
}

double e_guard_scale(const Robot& robot, const GuardBounds& g, const State& s, const Kinematics& k, const VecQ& u_q,
                     double horizon) {
  double scale = 1.0;
  // Each guarded quantity tightens the factor.
  // (11): every limit plane on its own. Each distance is affine in q, so
  // its rate is exact, and the minimum over planes is continuous in q.
  const double db = g.distance;
  const double eta_d = g.eta_d;
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (j.has_min()) scale = std::min(scale, barrier_factor(s.q[i] - j.min - db, u_q[i], horizon, eta_d));
    if (j.has_max()) scale = std::min(scale, barrier_factor(j.max - s.q[i] - db, -u_q[i], horizon, eta_d));
  }
  for (int r = 0; r < robot.num_constraints(); ++r) {
    const double norm = robot.A.row(r).stableNorm();
    const double margin = (robot.b[r] - robot.A.row(r).dot(s.q)) / norm - db;
    scale = std::min(scale, barrier_factor(margin, -robot.A.row(r).dot(u_q) / norm, horizon, eta_d));
  }
  // (10): the rate of sigma_min^2 along u_q, as a secant over a short step
  // (sigma_min^2 does not depend on the platform pose, so the arm alone
  // moves). The secant is continuous in q and u_q even where the two
  // singular values cross, where the derivative is not. The point ahead
  // needs J J^T only (sigma_min_sq_near).
  const double lambda = min_eigenvalue_sym2(k.JJt);
  constexpr double kSecant = 1e-2;  // the secant's step, as a fraction of the horizon
  const double h = kSecant * horizon;
  State ahead;
  ahead.x = s.x;
  ahead.y = s.y;
  ahead.theta = s.theta;
  ahead.q.resize(robot.n);
  for (int i = 0; i < robot.n; ++i) ahead.q[i] = s.q[i] + h * u_q[i];
  const double margin = lambda - g.sigma_sq;
  // When even the largest drop of sigma_min^2 that the step ahead could
  // make leaves the factor at 1, the point ahead is not evaluated: the
  // factor is exactly 1 either way (sigma_sq_drop_bound, e_guard.hpp).
  if (!robot.tree.active && margin > 0.0) {
    const double tr = k.JJt(0, 0) + k.JJt(1, 1);
    // horizon * (-rate) = (horizon / h) (lambda - lambda_ahead), horizon / h
    // = 1 / kSecant to rounding; the relative 1e-6 and the 1e-9 tr [m^2]
    // cover the rounding of both eigenvalues, of the bound itself and the
    // drift of the carried headings, all orders of magnitude smaller.
    const double worst =
        (1.0 / kSecant) * (1.0 + 1e-6) * (sigma_sq_drop_bound(robot, s.q, ahead.q, lambda) + 1e-9 * tr);
    if (worst <= margin) return scale;
  }
  const double rate = (sigma_min_sq_near(robot, s, k, ahead) - lambda) / h;
  scale = std::min(scale, barrier_factor(margin, rate, horizon, g.eta_s));
  return scale;
}

}  // namespace mm

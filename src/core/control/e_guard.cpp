#include "core/control/e_guard.hpp"

#include <algorithm>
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
  const double h = 1e-2 * horizon;
  State ahead;
  ahead.x = s.x;
  ahead.y = s.y;
  ahead.theta = s.theta;
  ahead.q.resize(robot.n);
  for (int i = 0; i < robot.n; ++i) ahead.q[i] = s.q[i] + h * u_q[i];
  const double rate = (sigma_min_sq_near(robot, s, k, ahead) - lambda) / h;
  scale = std::min(scale, barrier_factor(lambda - g.sigma_sq, rate, horizon, g.eta_s));
  return scale;
}

}  // namespace mm

#include "core/control/e_guard.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

double barrier_factor(double margin, double rate, double horizon, double eta) {
  // (m+ + eta) / (T r- + eta): continuous in margin and rate everywhere,
  // also below the barrier (m < 0), where m+ / (T r-) would jump from 0 to
  // 1 as the rate changes sign; >= 1 for a quantity moving away.
  const double f = (std::max(0.0, margin) + eta) / (horizon * std::max(0.0, -rate) + eta);
  return std::min(1.0, f);
}

double guard_sigma_sq_bound(const ControllerParams& p) {
  const double hard = 1.0 / (p.rho * p.rho), sw = 1.0 / (p.rho_switch * p.rho_switch);
  return hard + kGuardFraction * (sw - hard);
}

double guard_distance_bound(const ControllerParams& p) { return p.eps_e + kGuardFraction * (p.eps_e_switch - p.eps_e); }

double e_guard_scale(const Robot& robot, const ControllerParams& p, const State& s, const Kinematics& k,
                     const VecQ& u_q, double horizon) {
  double scale = 1.0;
  // Each guarded quantity tightens the factor; its eta is a hundredth of
  // the gap between its hard bound and its switching threshold.
  // (11): every limit plane on its own. Each distance is affine in q, so
  // its rate is exact, and the minimum over planes is continuous in q.
  const double db = guard_distance_bound(p);
  const double eta_d = kGuardSoftening * (p.eps_e_switch - p.eps_e);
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
  // singular values cross, where the derivative is not.
  const double lambda = min_eigenvalue_sym2(k.JJt);
  const double h = 1e-2 * horizon;
  State ahead = s;
  ahead.q.noalias() += h * u_q;
  Kinematics ka;
  compute_kinematics_near(robot, s, k, ahead, ka, Scope::Laws);  // J J^T is all it needs
  const double eta_s = kGuardSoftening * (1.0 / (p.rho_switch * p.rho_switch) - 1.0 / (p.rho * p.rho));
  const double rate = (min_eigenvalue_sym2(ka.JJt) - lambda) / h;
  scale = std::min(scale, barrier_factor(lambda - guard_sigma_sq_bound(p), rate, horizon, eta_s));
  return scale;
}

}  // namespace mm

#include "core/control/switching.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/mode_laws.hpp"

namespace mm {

const char* e_exit_name(EExit e) {
  constexpr const char* kNames[kEExitCount] = {"", "||J^+|| >= rho'", "d(q, F^c) <= eps^e'", "predicted ||J^+|| >= rho",
                                               "predicted d(q, F^c) <= eps^e"};
  return kNames[static_cast<int>(e)];
}

const char* e_exit_key(EExit e) {
  constexpr const char* kKeys[kEExitCount] = {"", "sigma", "distance", "sigma_ahead", "distance_ahead"};
  return kKeys[static_cast<int>(e)];
}

EExit e_exit_rule(const Robot& robot, const State& s, const Kinematics& k, const ControllerParams& p,
                  const SwitchRates& rates, double horizon) {
  // ||J^+|| >= rho'  <=>  sigma_min^2 <= 1 / rho'^2
  if (k.sigma_min_sq * p.rho_switch * p.rho_switch <= 1.0) return EExit::Sigma;
  if (k.d_feas <= p.eps_e_switch) return EExit::Distance;
  if (!p.predictive_switch || !rates.valid) return EExit::None;
  // Only approaching motion counts: a rate that moves away is not extrapolated.
  const double lambda_pred = k.sigma_min_sq + std::min(0.0, rates.sigma_min_sq) * horizon;
  if (lambda_pred * p.rho * p.rho <= 1.0) return EExit::SigmaAhead;
  return feasible_distance_ahead(robot, s.q, rates.qdot, horizon) <= p.eps_e ? EExit::DistanceAhead : EExit::None;
}

bool reached_q_star(const VecQ& q, const ControllerParams& p) {
  const VecQ e = joint_error_to_star(q, p.q_star);
  // ||e|| >= |e_i|, and the computed norm (a sum of squares, then a square
  // root) stays within a few roundings of that: one joint beyond the
  // threshold by a relative 1e-12 settles it without the norm, as nearly
  // every step of m does. NaN takes the norm, as before.
  const double clear = p.delta_m_switch * (1.0 + 1e-12);
  for (int i = 0; i < e.size(); ++i) {
    if (std::abs(e[i]) > clear) return false;
  }
  return e.norm() <= p.delta_m_switch;
}

double effective_eps_m_switch(const Kinematics& k, const ControllerParams& p) {
  return std::min(p.eps_m_switch, 0.4 * k.f_norm());
}

double ee_hold_weight(const Kinematics& k, const ControllerParams& p) {
  const double r = k.f_norm() / p.eps_m;
  return r >= 1.0 ? 1.0 : r * r;
}

bool platform_blocks_m(const Kinematics& k, const ControllerParams& p, double abs_align_rate, double horizon) {
  if (k.f_norm() < p.eps_m) return false;
  const double a = std::abs(k.align);
  const double eps_switch = effective_eps_m_switch(k, p);
  if (a <= eps_switch) return true;
  // The hard bound eps^m shrinks with eps^m' for a folded arm.
  const double eps_hard = p.eps_m * eps_switch / p.eps_m_switch;
  return p.predictive_switch && a + std::min(0.0, abs_align_rate) * horizon <= eps_hard;
}

double p_exit_threshold(const Kinematics& k, const ControllerParams& p) {
  // In p the arm is fixed in the world, so |align| = ||f|| |cos| <= ||f||.
  const double eps_switch = effective_eps_m_switch(k, p);
  const double reachable = eps_switch + 0.5 * (k.f_norm() - eps_switch);
  return std::min(p.delta_p, reachable);
}

double p_direction(const Kinematics& k, const VecQ& q, const ControllerParams& p, double align_at_star) {
  const double dq1 = wrap_angle(p.q_star[0] - q[0]);
  if (std::abs(dq1) > 1e-3) return dq1 > 0 ? -1.0 : 1.0;
  // In p, d(align)/dt = u_w <R e2, f>.
  const double gain = k.lateral.dot(k.f);
  const double s = (align_at_star >= 0 ? 1.0 : -1.0) * (gain >= 0 ? 1.0 : -1.0);
  return s;
}

}  // namespace mm

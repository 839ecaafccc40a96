// Parameters of the hybrid controller. Names follow the paper's symbols; the
// scenario keys are the field names under [controller]. Defaults are the
// paper's section V values where it gives them, else documented choices.
#pragma once

#include "core/model/types.hpp"

namespace mm {

struct ControllerParams {
  // --- Switching thresholds (section IV) ---
  double rho = 5.0;              // rho: bound (10) on ||J^+|| in e
  double rho_switch = 4.0;       // rho': e -> t -> m when ||J^+|| >= rho' (12)
  double eps_e = 0.05;           // eps^e: bound (11) on d(q, F^c), every mode
  double eps_e_switch = 0.15;    // eps^e': e -> t -> m when d(q, F^c) <= eps^e' (12)
  double delta_m_switch = 0.05;  // delta^m': m -> t -> e when ||q - q*|| <= delta^m' (16)
  double eps_m = 0.05;           // eps^m [m]: m-mode law is scaled down below it (docs/controller.md, "m (18)")
  double eps_m_switch = 0.15;    // eps^m' [m]: m -> t -> p when |align| <= eps^m' (17)
  double delta_p = 0.4;          // delta^p [m]: p -> t -> m when |align| >= delta^p (21)
  double dtau_t = 0.05;          // dtau^t [s]: half the duration of t

  // --- Mode laws (docs/controller.md, "The laws") ---
  double k_e = 1.0;              // [1/s] e: u_e = sat(v_ff + k_e (p_ref - p_e), v_e_max)
  double v_e_max = 1.0;          // [m/s] EE speed bound of the e law
  double k_m = 1.0;              // [1/s] m: u_q = k_m (q* - q), q1 wrapped
  double w_p = 0.5;              // [rad/s] platform turn rate in p
  bool platform_assist = false;  // e: move the platform too (docs/controller.md)
  double k_assist = 0.5;         // [1/s] gain of the platform-assist law
  // Trigger e -> t -> m early when ||J^+|| or d(q, F^c), extrapolated at
  // their measured rates over dtau^t, would break (10) or (11) (docs/controller.md, "Where mmsim departs": predictive
  // switching).
  bool predictive_switch = true;

  // --- Input bounds (8) ---
  double u_v_max = 1.0;  // U_v [m/s]
  double u_w_max = 1.5;  // U_w [rad/s]
  VecQ u_q_max;          // U_qi per joint [rad/s or m/s]

  // --- Desired operating configuration ---
  VecQ q_star;  // q*, from [[joints]] q_star
};

}  // namespace mm

#include "core/sim/run_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

namespace {
// The EE must hold still in m, p and in transitions between the two.
bool ee_held(const ModeState& m) {
  auto joint_space = [](Mode x) { return x == Mode::M || x == Mode::P; };
  return m.mode == Mode::T ? joint_space(m.from) && joint_space(m.to) : joint_space(m.mode);
}
}  // namespace

void RunMonitor::observe(const Simulation& sim) {
  const ModeState& m = sim.mode();
  const Kinematics& k = sim.kinematics();
  if (!started_ || m.mode != last_mode_) ++sum_.intervals[static_cast<int>(m.mode)];
  started_ = true;
  last_mode_ = m.mode;

  if (sim.controller().in_rho_guarantee()) sum_.max_jpinv_e = std::max(sum_.max_jpinv_e, k.jpinv());
  sum_.min_d_feas = std::min(sum_.min_d_feas, k.d_feas);

  if (ee_held(m)) {
    if (!in_still_) still_start_ = k.p_e;
    in_still_ = true;
    sum_.max_ee_drift_mp = std::max(sum_.max_ee_drift_mp, (k.p_e - still_start_).norm());
  } else {
    in_still_ = false;
  }

  const double err = sim.tracking_error();
  if (m.mode == Mode::E && !sim.reference().finished) {
    if (err <= sim.scenario().sim.tolerance) on_path_ = true;
    if (on_path_) {
      ++sum_.track_steps_e;
      track_sum_sq_ += err * err;
      sum_.track_max_e = sum_.track_steps_e == 1 ? err : std::max(sum_.track_max_e, err);
      sum_.track_rms_e = std::sqrt(track_sum_sq_ / static_cast<double>(sum_.track_steps_e));
    }
  }
  const bool ok = m.mode == Mode::E && err <= sim.scenario().sim.tolerance;
  if (ok && !converged_now_) sum_.t_converged = sim.time();
  converged_now_ = ok;
  sum_.converged = ok;
  if (!ok) sum_.t_converged = std::numeric_limits<double>::quiet_NaN();
  sum_.final_error = err;
  sum_.steps = sim.step_count();
}

}  // namespace mm

#include "core/coop/coop_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

namespace {

double ee_distance(const CoopSimulation& sim, int i, int j) {
  return (sim.robot(i).kinematics().p_e - sim.robot(j).kinematics().p_e).norm();
}

}  // namespace

CoopMonitor::CoopMonitor(const CoopSimulation& sim) : robots_(static_cast<std::size_t>(sim.num_robots())) {
  for (int i = 0; i < sim.num_robots(); ++i) {
    for (int j = i + 1; j < sim.num_robots(); ++j) distance0_.push_back(ee_distance(sim, i, j));
  }
  path_length_ = sim.scenario().object_path.total_length();
}

void CoopMonitor::observe(const CoopSimulation& sim) {
  bool all = true;
  for (int i = 0; i < sim.num_robots(); ++i) {
    robots_[static_cast<std::size_t>(i)].observe(sim.robot(i));
    all = all && robots_[static_cast<std::size_t>(i)].summary().converged;
  }
  std::size_t pair = 0;
  for (int i = 0; i < sim.num_robots(); ++i) {
    for (int j = i + 1; j < sim.num_robots(); ++j) {
      max_stretch_ = std::max(max_stretch_, std::abs(ee_distance(sim, i, j) - distance0_[pair++]));
    }
  }
  const Pose2 ref = sim.reference_pose();
  const Pose2 fit = sim.fitted_pose();
  max_object_error_ = std::max(max_object_error_, (fit.p - ref.p).norm());
  max_heading_error_ = std::max(max_heading_error_, std::abs(wrap_angle(fit.phi - ref.phi)));
  path_finished_ = sim.path_finished();
  path_s_ = std::min(sim.path_s(), path_length_);  // s itself runs on past the end
  const bool ok = all && path_finished_;
  if (ok && !converged_now_) t_converged_ = sim.time();
  if (!ok) t_converged_ = std::numeric_limits<double>::quiet_NaN();
  converged_now_ = ok;
  steps_ = sim.step_count();
}

CoopSummary CoopMonitor::summary() const {
  CoopSummary s;
  s.converged = converged_now_;
  s.t_converged = t_converged_;
  s.path_finished = path_finished_;
  s.path_s = path_s_;
  s.path_length = path_length_;
  s.max_grasp_stretch = max_stretch_;
  s.max_object_error = max_object_error_;
  s.max_object_heading_error = max_heading_error_;
  s.steps = steps_;
  for (const RunMonitor& m : robots_) {
    s.robots.push_back(m.summary());
    s.final_error = std::max(s.final_error, m.summary().final_error);
  }
  return s;
}

}  // namespace mm

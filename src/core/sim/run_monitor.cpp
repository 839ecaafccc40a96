#include "core/sim/run_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

namespace {

double ee_distance(const Run& run, int i, int j) {
  return (run.robot(i).kinematics().p_e - run.robot(j).kinematics().p_e).norm();
}

}  // namespace

RunMonitor::RunMonitor(const Run& run)
    : robots_(static_cast<std::size_t>(run.num_robots())), has_transport_(run.transport() != nullptr) {
  if (!has_transport_) return;
  for (int i = 0; i < run.num_robots(); ++i) {
    for (int j = i + 1; j < run.num_robots(); ++j) distance0_.push_back(ee_distance(run, i, j));
  }
  transport_.path_length = run.transport()->path_length();
}

void RunMonitor::observe(const Run& run) {
  bool ok = true;
  for (int i = 0; i < run.num_robots(); ++i) {
    RobotMonitor& m = robots_[static_cast<std::size_t>(i)];
    m.observe(run.robot(i));
    ok = ok && m.summary().converged;
  }
  if (has_transport_) {
    std::size_t pair = 0;
    for (int i = 0; i < run.num_robots(); ++i) {
      for (int j = i + 1; j < run.num_robots(); ++j) {
        transport_.max_grasp_stretch =
            std::max(transport_.max_grasp_stretch, std::abs(ee_distance(run, i, j) - distance0_[pair++]));
      }
    }
    const Pose2 ref = run.reference_pose();
    const Pose2 fit = run.fitted_pose();
    transport_.max_object_error = std::max(transport_.max_object_error, (fit.p - ref.p).norm());
    transport_.max_object_heading_error =
        std::max(transport_.max_object_heading_error, std::abs(wrap_angle(fit.phi - ref.phi)));
    transport_.path_finished = run.path_finished();
    transport_.path_s = std::min(run.path_s(), transport_.path_length);  // s itself runs on past the end
    ok = ok && transport_.path_finished;
  }
  if (ok && !converged_now_) t_converged_ = run.time();
  if (!ok) t_converged_ = std::numeric_limits<double>::quiet_NaN();
  converged_now_ = ok;
  steps_ = run.step_count();
}

RunSummary RunMonitor::summary() const {
  RunSummary s;
  s.converged = converged_now_;
  s.t_converged = t_converged_;
  s.steps = steps_;
  if (has_transport_) s.transport = transport_;
  for (const RobotMonitor& m : robots_) {
    s.robots.push_back(m.summary());
    s.final_error = std::max(s.final_error, m.summary().final_error);
  }
  return s;
}

}  // namespace mm

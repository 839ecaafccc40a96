#include "core/coop/coop_simulation.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

CoopSimulation::CoopSimulation(const CoopScenario& scenario) : scenario_(scenario) {
  scenario_.object_path.prepare();
  for (const CoopRobot& r : scenario_.robots) {
    references_.push_back(std::make_unique<GraspReference>(scenario_.object_path, r.grasp));
    robots_.push_back(std::make_unique<Simulation>(r.scenario, references_.back().get()));
    grasp_centroid_ += r.grasp;
  }
  grasp_centroid_ /= static_cast<double>(robots_.size());
  share_path_rate();
}

// Each robot's rate rises to 1 in e and falls to 0 over the first half of
// e -> t; elsewhere it is 0. Their minimum is > 0 only when every robot is
// in e or in such a first half. Capping every controller to it keeps the
// robots' path parameters equal (same speed, same rate, same additions)
// and each feed-forward equal to the reference's true velocity.
void CoopSimulation::share_path_rate() {
  rate_ = 1.0;
  for (const auto& r : robots_) rate_ = std::min(rate_, r->controller().path_rate());
  for (const auto& r : robots_) {
    r->cap_path_rate(rate_);
    r->prepare_controls();
  }
}

void CoopSimulation::step() {
  for (const auto& r : robots_) r->advance();
  share_path_rate();
}

void CoopSimulation::reset() {
  for (const auto& r : robots_) r->reset();
  share_path_rate();
}

// 2-D Procrustes: the rotation that best maps the grasp points (about their
// centroid) onto the EEs (about theirs), then the translation.
Pose2 CoopSimulation::fitted_pose() const {
  Vec2 ee_centroid = Vec2::Zero();
  for (const auto& r : robots_) ee_centroid += r->kinematics().p_e;
  ee_centroid /= static_cast<double>(robots_.size());
  double dot = 0.0, crs = 0.0;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Vec2 g = scenario_.robots[i].grasp - grasp_centroid_;
    const Vec2 e = robots_[i]->kinematics().p_e - ee_centroid;
    dot += g.dot(e);
    crs += cross(g, e);
  }
  Pose2 pose;
  // Unwrapped next to the reference heading, so the two compare directly.
  const double ref_phi = reference_pose().phi;
  pose.phi = ref_phi + wrap_angle(std::atan2(crs, dot) - ref_phi);
  pose.p = ee_centroid - (object_point(Pose2{Vec2::Zero(), pose.phi}, grasp_centroid_));
  return pose;
}

bool CoopSimulation::finite() const {
  return std::all_of(robots_.begin(), robots_.end(), [](const auto& r) { return r->finite(); });
}

}  // namespace mm

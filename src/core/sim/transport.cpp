#include "core/sim/transport.hpp"

#include <cmath>

namespace mm {

Transport::Transport(const TransportSpec& spec) : spec_(&spec) {
  references_.reserve(spec.grasps.size());
  for (const Vec2& g : spec.grasps) {
    references_.emplace_back(spec.object_path, g);
    grasp_centroid_ += g;
  }
  grasp_centroid_ /= static_cast<double>(spec.grasps.size());
}

// 2-D Procrustes: the rotation that best maps the grasp points (about their
// centroid) onto the EEs (about theirs), then the translation.
Pose2 Transport::fitted_pose(const Vec2* ee, double s) const {
  const std::size_t n = spec_->grasps.size();
  Vec2 ee_centroid = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) ee_centroid += ee[i];
  ee_centroid /= static_cast<double>(n);
  double dot = 0.0, crs = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 g = spec_->grasps[i] - grasp_centroid_;
    const Vec2 e = ee[i] - ee_centroid;
    dot += g.dot(e);
    crs += cross(g, e);
  }
  Pose2 pose;
  // Unwrapped next to the reference heading, so the two compare directly.
  const double ref_phi = reference_pose(s).phi;
  pose.phi = ref_phi + wrap_angle(std::atan2(crs, dot) - ref_phi);
  pose.p = ee_centroid - object_point(Pose2{Vec2::Zero(), pose.phi}, grasp_centroid_);
  return pose;
}

}  // namespace mm

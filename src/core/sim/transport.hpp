// What is specific to cooperative transport at run time: each robot's
// reference (its grasp point carried along the object's pose path) and the
// object pose that the EEs imply. The shared path rate is the run's
// (sim/run.cpp), since it couples the robots' controllers.
#pragma once

#include <vector>

#include "core/spec/transport_spec.hpp"
#include "core/path/reference_source.hpp"

namespace mm {

// One robot's reference: its grasp point, fixed in the object frame, on the
// object's reference pose at s.
class GraspReference final : public ReferenceSource {
 public:
  // path must outlive this; grasp: the point in the object frame [m].
  GraspReference(const PosePath& path, const Vec2& grasp) : path_(&path), grasp_(grasp) {}

  // p = c + R(phi) g; d p / d s = dc/ds + dphi/ds S R(phi) g, not a unit
  // vector: the e law's feed-forward is rate * speed * tangent, which is then
  // exactly the grasp point's velocity.
  RefSample sample(double s) const override {
    const PoseSample ps = sample_pose_path(*path_, s);
    RefSample r;
    r.p = object_point(ps.pose, grasp_);
    r.tangent = ps.dp_ds + ps.dphi_ds * perp(Vec2(r.p - ps.pose.p));
    r.finished = ps.finished;
    return r;
  }
  const Vec2& grasp() const { return grasp_; }

 private:
  const PosePath* path_;
  Vec2 grasp_;
};

class Transport {
 public:
  // spec must outlive this, with its path prepared.
  explicit Transport(const TransportSpec& spec);
  Transport(const Transport&) = delete;  // the robots point at references_
  Transport& operator=(const Transport&) = delete;

  const ReferenceSource* reference(int robot) const { return &references_[static_cast<std::size_t>(robot)]; }
  const TransportSpec& spec() const { return *spec_; }
  double path_length() const { return spec_->object_path.total_length(); }
  bool path_finished(double s) const { return !(s < path_length()); }
  // The object's reference pose at path parameter s [m].
  Pose2 reference_pose(double s) const { return sample_pose_path(spec_->object_path, s).pose; }
  // The object pose that best fits the EEs ee[0 .. n-1] (least squares
  // over the grasp points: with the grasp never stretched, the pose the
  // object has), its heading unwrapped next to the reference's at s.
  Pose2 fitted_pose(const Vec2* ee, double s) const;

 private:
  const TransportSpec* spec_;
  std::vector<GraspReference> references_;  // one per robot; never resized
  Vec2 grasp_centroid_ = Vec2::Zero();      // mean grasp point, object frame [m]
};

}  // namespace mm

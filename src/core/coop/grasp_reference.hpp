// One robot's reference in cooperative transport: its grasp point, fixed in
// the object frame, carried along the object's reference pose path.
#pragma once

#include "core/coop/pose_path.hpp"
#include "core/sim/reference_source.hpp"

namespace mm {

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

}  // namespace mm

#include "core/path/pose_path.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

void PosePath::prepare() {
  cumulative.assign(1, 0.0);
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const Vec2 dp = poses[k + 1].p - poses[k].p;
    const double dphi = heading_scale * (poses[k + 1].phi - poses[k].phi);
    cumulative.push_back(cumulative.back() + std::sqrt(dp.squaredNorm() + dphi * dphi));
  }
}

Vec2 object_point(const Pose2& pose, const Vec2& g) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  return pose.p + Vec2(c * g.x() - s * g.y(), s * g.x() + c * g.y());
}

PoseSample sample_pose_path(const PosePath& path, double s) {
  PoseSample r;
  const double total = path.total_length();
  if (path.poses.empty()) return r;
  if (!(s < total)) {
    r.pose = path.poses.back();
    return r;
  }
  s = std::max(s, 0.0);
  // Segment k spans [cumulative[k], cumulative[k + 1]).
  const auto it = std::upper_bound(path.cumulative.begin(), path.cumulative.end(), s);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - path.cumulative.begin() - 1));
  k = std::min(k, path.cumulative.size() - 2);
  const Pose2& a = path.poses[k];
  const Pose2& b = path.poses[k + 1];
  const double len = path.segment_length(k);
  const double u = len > 0.0 ? (s - path.cumulative[k]) / len : 1.0;
  const double h = u * u * (3.0 - 2.0 * u);
  const double dh_ds = len > 0.0 ? 6.0 * u * (1.0 - u) / len : 0.0;
  r.pose.p = a.p + h * (b.p - a.p);
  r.pose.phi = a.phi + h * (b.phi - a.phi);
  r.dp_ds = dh_ds * (b.p - a.p);
  r.dphi_ds = dh_ds * (b.phi - a.phi);
  r.finished = false;
  return r;
}

}  // namespace mm

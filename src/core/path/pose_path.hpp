// The reference of a carried object: a polyline of planar poses (position
// and heading) parametrised by a path parameter s [m]. Each segment is eased
// in and out (smoothstep), so the object comes to rest at every vertex and
// at the end, and the grasp points' feed-forward, and with it the robots'
// controls, stay continuous through the corners.
#pragma once

#include <vector>

#include "core/model/types.hpp"

namespace mm {

struct Pose2 {
  Vec2 p = Vec2::Zero();  // object frame origin, world frame [m]
  double phi = 0.0;       // object heading, world frame [rad], not wrapped
};

struct PosePath {
  std::vector<Pose2> poses;  // vertices; at least 2
  double speed = 0.1;        // ds/dt while s advances [m/s]
  // Length that turns a heading change into path length [m]: segment k is
  // l_k = sqrt(|dp|^2 + (heading_scale dphi)^2) long, so a pure turn has a
  // length too. The loader sets it to the largest grasp radius.
  double heading_scale = 1.0;

  std::vector<double> cumulative;  // s at each vertex; filled by prepare()
  void prepare();
  double total_length() const { return cumulative.empty() ? 0.0 : cumulative.back(); }
  double segment_length(std::size_t k) const { return cumulative[k + 1] - cumulative[k]; }
};

struct PoseSample {
  Pose2 pose;
  Vec2 dp_ds = Vec2::Zero();  // d p / d s [m/m]
  double dphi_ds = 0.0;       // d phi / d s [rad/m]
  bool finished = true;       // s is at or past the end: the pose no longer moves
};

// The smoothstep h(u) = u^2 (3 - 2u) and its slope h'(u) = 6u(1 - u) <= 3/2.
inline constexpr double kMaxEaseSlope = 1.5;

// Allocation-free (the hot path samples it twice per robot and step).
PoseSample sample_pose_path(const PosePath& path, double s);

// A point fixed in the object frame (g [m]) at pose: p + R(phi) g.
Vec2 object_point(const Pose2& pose, const Vec2& g);

}  // namespace mm

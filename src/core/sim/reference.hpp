// The EE reference: a set-point or a path parametrised by arc length s [m].
// Per Remark 3, s advances only in e and in the first half of e -> t; the
// simulation owns s, this file only maps s to a point.
#pragma once

#include <vector>

#include "core/model/types.hpp"

namespace mm {

enum class PathKind { SetPoint, Circle, Polyline };

struct Path {
  PathKind kind = PathKind::SetPoint;
  Vec2 target = Vec2::Zero();  // set-point [m], world frame
  Vec2 center = Vec2::Zero();  // circle centre [m]
  double radius = 1.0;         // circle radius [m]
  double start_angle = 0.0;    // circle: polar angle of s = 0 [rad]
  std::vector<Vec2> points;    // polyline vertices [m]
  bool loop = false;           // polyline: close and repeat
  double speed = 0.2;          // ds/dt while s advances [m/s]

  // Cumulative arc length at each vertex; filled by prepare().
  std::vector<double> cumulative;
  void prepare();
  double total_length() const;  // polyline (closed when loop) [m]
};

struct RefSample {
  Vec2 p = Vec2::Zero();        // reference point [m]
  Vec2 tangent = Vec2::Zero();  // d p / d s (unit, or 0 at a set-point or path end)
  bool finished = true;         // the reference no longer moves (set-point, or end of an open path)
};

RefSample sample_path(const Path& path, double s);

}  // namespace mm

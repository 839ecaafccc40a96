// The EE reference: a set-point or a path parametrised by arc length s [m].
// Per Remark 3, s advances only in e and in the first half of e -> t; the
// simulation owns s, this file only maps s to a point.
//
// Open paths (a polyline without loop, a circle or lemniscate with laps > 0)
// end: over their last stop_length() metres of geometry the reference slows
// down linearly to rest, so that the feed-forward, and the controls, go to 0
// continuously; it stands still at the end point from s = end_s() on.
#pragma once

#include <string_view>
#include <vector>

#include "core/model/types.hpp"

namespace mm {

enum class PathKind { SetPoint, Circle, Polyline, Lemniscate };

// "target", "circle", "polyline", "lemniscate".
std::string_view path_kind_name(PathKind kind);

struct Path {
  PathKind kind = PathKind::SetPoint;
  Vec2 target = Vec2::Zero();  // set-point [m], world frame
  Vec2 center = Vec2::Zero();  // circle or lemniscate centre [m]
  double radius = 1.0;         // circle radius [m]
  double start_angle = 0.0;    // circle: polar angle of s = 0 [rad]
  // Lemniscate of Gerono, half-width a = size: (a sin t, a sin t cos t)
  // rotated by angle [rad] about the centre; s = 0 at the centre, heading
  // at 45 degrees to the rotated +x axis (p'(0) = (a, a)). Smooth: its largest curvature is about
  // 4.79 / a, on the inner bends of the lobes (1 / a at the tips).
  double size = 1.0;         // [m]
  double angle = 0.0;        // [rad]
  double laps = 0.0;         // circle, lemniscate: > 0 an open path of that many laps; 0 repeat forever
  std::vector<Vec2> points;  // polyline vertices [m]
  bool loop = false;         // polyline: close and repeat
  double speed = 0.2;        // ds/dt while s advances [m/s]

  // Polyline: cumulative arc length at each vertex. Lemniscate: cumulative
  // arc length at the table parameters t_k = 2 pi k / kLemniscateTable.
  // Filled by prepare().
  std::vector<double> cumulative;
  void prepare();
  // One lap: the polyline (closed when loop), circle or lemniscate [m].
  double total_length() const;
  // Length of the geometry the reference travels on an open path:
  // total_length() times laps for a circle or lemniscate; infinite for a
  // repeating path, 0 at a set-point [m].
  double open_length() const;
  bool open() const;
  // Length over which an open path's reference slows down to rest [m].
  double stop_length() const;
  // s at which an open path's reference comes to rest; infinite otherwise.
  double end_s() const;
};

inline constexpr int kLemniscateTable = 1024;

struct RefSample {
  Vec2 p = Vec2::Zero();  // reference point [m]
  // d p / d s: unit along the path, shorter while stopping, 0 at rest; on a
  // polyline it turns linearly through each corner over +-5 cm (reference.cpp)
  Vec2 tangent = Vec2::Zero();
  bool finished = true;  // the reference no longer moves (set-point, or end of an open path)
};

RefSample sample_path(const Path& path, double s);
// The geometry alone: the point at arc length u along one lap (wrapped),
// without an open path's stop. For drawing.
Vec2 point_on_lap(const Path& path, double u);

}  // namespace mm

#include "scene/manipulability.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/kinematics.hpp"

namespace mm::scene {

EllipseAxes manipulability_axes(const Mat2& m) {
  const double a = m(0, 0), b = m(0, 1), c = m(1, 1);
  const double disc = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  EllipseAxes e;
  e.major = std::sqrt(std::max(0.0, 0.5 * (a + c) + disc));
  // The small eigenvalue as det / lambda_max: no cancellation near a singularity.
  e.minor = std::sqrt(min_eigenvalue_sym2(m));
  // The eigenvector of the larger eigenvalue of [[a, b], [b, c]] is at
  // half the angle of (a - c, 2 b).
  e.angle = 0.5 * std::atan2(2.0 * b, a - c);
  return e;
}

}  // namespace mm::scene

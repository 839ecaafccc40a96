// The manipulability ellipse {J u : ||u|| <= 1} at the EE: its semi-axes
// are the singular values of J (the square roots of the eigenvalues of
// J J^T), along the eigenvectors of J J^T. Its minor axis is 1 / ||J^+||,
// the quantity the e -> m switch watches.
#pragma once

#include "core/model/types.hpp"

namespace mm::scene {

struct EllipseAxes {
  double major = 0.0;  // sigma_max [m per unit joint rate]
  double minor = 0.0;  // sigma_min
  double angle = 0.0;  // world angle of the major axis [rad], in (-pi/2, pi/2]
};

// From the symmetric 2x2 J J^T, in closed form (no iteration, no heap).
EllipseAxes manipulability_axes(const Mat2& JJt);

}  // namespace mm::scene

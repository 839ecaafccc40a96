// A reference other than the scenario's own path: maps the path parameter
// s [m] to the point the EE must reach and its derivative d p / d s. The
// cooperative transport gives each robot its grasp point on the object's
// reference pose this way.
#pragma once

#include "core/path/reference.hpp"

namespace mm {

class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  // Called twice per step: must not allocate.
  virtual RefSample sample(double s) const = 0;
};

}  // namespace mm

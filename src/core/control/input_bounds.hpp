// Input bounds (8) by uniform scaling (docs/controller.md, "Input bounds (8)"): every mode's command is
// linear in its joint or EE part, so scaling (u_v, u_w, u_q) by one factor
// keeps the mode's constraint exact (EE still in m and p, EE direction in e)
// while |u_v| <= U_v, |u_w| <= U_w and |u_qi| <= U_qi. The factor is a
// continuous function of the command, so continuity is kept too.
#pragma once

#include "core/control/params.hpp"
#include "core/model/state.hpp"

namespace mm {

// The largest factor in (0, 1] that brings c within the bounds.
double bound_scale(const Controls& c, const ControllerParams& p);

inline void apply_input_bounds(Controls& c, const ControllerParams& p) {
  const double s = bound_scale(c, p);
  c.u_v *= s;
  c.u_w *= s;
  c.u_q *= s;
}

}  // namespace mm

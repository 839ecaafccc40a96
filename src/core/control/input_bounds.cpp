#include "core/control/input_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

namespace {
// Tightens s so that s * |u| <= bound.
void tighten(double& s, double u, double bound) {
  const double a = std::abs(u);
  if (a * s > bound) s = bound / a;
}
}  // namespace

double bound_scale(const Controls& c, const ControllerParams& p) {
  double s = 1.0;
  tighten(s, c.u_v, p.u_v_max);
  tighten(s, c.u_w, p.u_w_max);
  for (int i = 0; i < c.u_q.size(); ++i) tighten(s, c.u_q[i], p.u_q_max[i]);
  return s;
}

}  // namespace mm

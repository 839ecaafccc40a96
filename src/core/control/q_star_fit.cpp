#include "core/control/q_star_fit.hpp"

#include <algorithm>
#include <cstdio>

namespace mm {

std::string fit_q_star_to_limits(const Robot& robot, ControllerParams& params) {
  // A little more than the conditions need, so the fitted q* passes them.
  const double margin = 1.05 * (params.eps_e_switch + params.delta_m_switch);
  std::string moved;
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    if (!j.has_min() && !j.has_max()) continue;
    double lo = j.min + margin, hi = j.max - margin;
    if (lo > hi) lo = hi = 0.5 * (j.min + j.max);
    const double fitted = std::clamp(params.q_star[i], lo, hi);
    if (fitted == params.q_star[i]) continue;
    char text[80];
    std::snprintf(text, sizeof text, "%sq*%d %.3f -> %.3f", moved.empty() ? "" : ", ", i + 1, params.q_star[i], fitted);
    moved += text;
    params.q_star[i] = fitted;
  }
  return moved.empty() ? moved : "kept q* feasible: " + moved;
}

}  // namespace mm

#include "core/model/types.hpp"

#include <cmath>
#include <numbers>

namespace mm {

double wrap_angle(double a) {
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;  // the common case, no division
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double w = std::remainder(a, two_pi);  // in [-pi, pi]
  if (w <= -std::numbers::pi) w += two_pi;
  return w;
}

}  // namespace mm

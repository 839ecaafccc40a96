#include "core/sim/integrator.hpp"

#include <cmath>

namespace mm {

namespace {
// sin(x) / x, accurate near 0.
// sin(x) / x; the series is exact to rounding for |x| < 1e-2 (next term x^6/5040).
double sinc(double x) {
  const double x2 = x * x;
  return std::abs(x) < 1e-2 ? 1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0)) : std::sin(x) / x;
}
}  // namespace

void integrate_zoh(State& s, const Controls& u, double dt, const Vec2& heading) {
  // With constant (u_v, u_w) the displacement is u_v dt along the chord
  // heading theta + u_w dt / 2, shortened by sinc(u_w dt / 2).
  const double half = 0.5 * u.u_w * dt;
  const double chord = u.u_v * dt * sinc(half);
  Vec2 mid;
  if (std::abs(half) <= kSmallAngle) {
    mid = rotate_small(heading, half);
  } else {
    ::sincos(s.theta + half, &mid.y(), &mid.x());
  }
  s.x += chord * mid.x();
  s.y += chord * mid.y();
  s.theta += u.u_w * dt;
  // Element by element: for a few joints Eigen's run-time-size loop
  // (alignment peeling, packets) costs more than the additions.
  for (int i = 0; i < s.q.size(); ++i) s.q[i] += dt * u.u_q[i];
}

}  // namespace mm

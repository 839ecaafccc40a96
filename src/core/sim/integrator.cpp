#include "core/sim/integrator.hpp"

#include <cmath>

namespace mm {

namespace {
// sin(x) / x, accurate near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
}  // namespace

void integrate_zoh(State& s, const Controls& u, double dt) {
  // With constant (u_v, u_w) the displacement is u_v dt along the chord
  // heading theta + u_w dt / 2, shortened by sinc(u_w dt / 2).
  const double half = 0.5 * u.u_w * dt;
  const double chord = u.u_v * dt * sinc(half);
  const double mid = s.theta + half;
  s.x += chord * std::cos(mid);
  s.y += chord * std::sin(mid);
  s.theta += u.u_w * dt;
  s.q.noalias() += dt * u.u_q;
}

}  // namespace mm

#include "sampling.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace mm::testing {

Scenario draw_sample(const Scenario& base, std::uint64_t seed, std::uint64_t index,
                     const SampleSpec& spec) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + index);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scenario s = base;
  const Robot& r = s.robot;
  // Uniform in the box (or the circle), then, with rows A q <= b, redrawn
  // until the margin holds for them too: uniform in F shrunk by the margin.
  // Without rows a sample takes one draw, as it always has.
  for (int attempt = 0;; ++attempt) {
    for (int i = 0; i < r.n; ++i) {
      const Joint& j = r.joints[i];
      if (!j.has_min() && !j.has_max()) {
        s.initial.q[i] = std::numbers::pi * (2 * unit(rng) - 1);
      } else {
        const double lo = j.min + spec.margin, hi = j.max - spec.margin;
        s.initial.q[i] = lo + (hi - lo) * unit(rng);
      }
    }
    if (r.num_constraints() == 0 || feasible_distance(r, s.initial.q) >= spec.margin) break;
    if (attempt == 100000) throw std::runtime_error("draw_sample: no q with the margin in F after 1e5 draws");
  }
  s.initial.theta = std::numbers::pi * (2 * unit(rng) - 1);
  const double rad = spec.target_radius * std::sqrt(unit(rng));
  const double ang = 2 * std::numbers::pi * unit(rng);
  s.path.kind = PathKind::SetPoint;
  s.path.target = Vec2(s.initial.x, s.initial.y) + rad * Vec2(std::cos(ang), std::sin(ang));
  return s;
}

}  // namespace mm::testing

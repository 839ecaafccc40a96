#include "core/study/sample_draw.hpp"

#include <cmath>
#include <numbers>

namespace mm::study {

std::mt19937_64 sample_generator(std::uint64_t seed, std::uint64_t index, int stream) {
  // The state stream keeps the seeding the convergence study has always used.
  const std::uint64_t base = seed * 0x9E3779B97F4A7C15ull + index;
  if (stream == 0) return std::mt19937_64(base);
  std::seed_seq seq{static_cast<std::uint32_t>(base), static_cast<std::uint32_t>(base >> 32),
                    static_cast<std::uint32_t>(stream)};
  return std::mt19937_64(seq);
}

double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool draw_initial(Scenario& s, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec) {
  std::mt19937_64 rng = sample_generator(seed, index, 0);
  const Robot& r = s.robot;
  constexpr int kMaxDraws = 10000;
  bool found = false;
  for (int attempt = 0; attempt < kMaxDraws && !found; ++attempt) {
    for (int i = 0; i < r.n; ++i) {
      const Joint& j = r.joints[i];
      double lo = -std::numbers::pi, hi = std::numbers::pi;  // no limit: every angle once
      if (j.has_min() && j.has_max()) {
        lo = j.min + spec.margin;
        hi = j.max - spec.margin;
      } else if (j.has_min()) {    // one limit (revolute; load_sweep_base refuses prismatic):
        lo = j.min + spec.margin;  // one turn of angles beyond it
        hi = lo + 2 * std::numbers::pi;
      } else if (j.has_max()) {
        hi = j.max - spec.margin;
        lo = hi - 2 * std::numbers::pi;
      }
      s.initial.q[i] = lo + (hi - lo) * unit_uniform(rng);
    }
    // Within the shrunk box the box part of d(q, F^c) is >= margin, so
    // only the rows of A can reject a draw.
    found = feasible_distance(r, s.initial.q.head(r.n)) >= spec.margin;
  }
  s.initial.theta = std::numbers::pi * (2 * unit_uniform(rng) - 1);
  const double rad = spec.target_radius * std::sqrt(unit_uniform(rng));
  const double ang = 2 * std::numbers::pi * unit_uniform(rng);
  s.path = Path{};
  s.path.kind = PathKind::SetPoint;
  s.path.target = Vec2(s.initial.x, s.initial.y) + rad * Vec2(std::cos(ang), std::sin(ang));
  return found;
}

}  // namespace mm::study

#include "core/study/sample_draw.hpp"

#include <cmath>
#include <numbers>

#include "core/model/kinematics.hpp"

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

namespace {

// q uniform in {q in F : d(q, F^c) >= margin} by rejection (sample_draw.hpp);
// false when kMaxDraws draws found none (q then holds the last draw).
bool draw_joints(std::mt19937_64& rng, const Robot& r, double margin, VecQ& q) {
  constexpr int kMaxDraws = 10000;
  bool found = false;
  for (int attempt = 0; attempt < kMaxDraws && !found; ++attempt) {
    for (int i = 0; i < r.n; ++i) {
      const Joint& j = r.joints[i];
      double lo = -std::numbers::pi, hi = std::numbers::pi;  // no limit: every angle once
      if (j.has_min() && j.has_max()) {
        lo = j.min + margin;
        hi = j.max - margin;
      } else if (j.has_min()) {  // one limit (revolute; load_sweep_base refuses prismatic):
        lo = j.min + margin;     // one turn of angles beyond it
        hi = lo + 2 * std::numbers::pi;
      } else if (j.has_max()) {
        hi = j.max - margin;
        lo = hi - 2 * std::numbers::pi;
      }
      q[i] = lo + (hi - lo) * unit_uniform(rng);
    }
    // Within the shrunk box the box part of d(q, F^c) is >= margin, so
    // only the rows of A can reject a draw.
    found = feasible_distance(r, q.head(r.n)) >= margin;
  }
  return found;
}

}  // namespace

bool draw_initial(RobotSpec& s, Path& reference, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec) {
  std::mt19937_64 rng = sample_generator(seed, index, 0);
  const bool found = draw_joints(rng, s.robot, spec.margin, s.initial.q);
  s.initial.theta = std::numbers::pi * (2 * unit_uniform(rng) - 1);
  const double rad = spec.target_radius * std::sqrt(unit_uniform(rng));
  const double ang = 2 * std::numbers::pi * unit_uniform(rng);
  reference = Path{};
  reference.kind = PathKind::SetPoint;
  reference.target = Vec2(s.initial.x, s.initial.y) + rad * Vec2(std::cos(ang), std::sin(ang));
  return found;
}

bool draw_grasping_starts(RunSpec& run, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec) {
  std::mt19937_64 rng = sample_generator(seed, index, 0);
  const Pose2& start = run.transport->object_path.poses.front();
  bool found = true;
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    RobotSpec& s = run.robots[i];
    found = draw_joints(rng, s.robot, spec.margin, s.initial.q) && found;
    s.initial.theta = std::numbers::pi * (2 * unit_uniform(rng) - 1);
    // The EE in the world is p_m + R(theta) f(q), with f(q) the EE in the
    // platform frame: with the platform at the origin it is R(theta) f(q).
    s.initial.x = 0.0;
    s.initial.y = 0.0;
    Kinematics k;
    compute_kinematics(s.robot, s.initial, k);
    const Vec2 platform = object_point(start, run.transport->grasps[i]) - k.p_e;
    s.initial.x = platform.x();
    s.initial.y = platform.y();
  }
  return found;
}

}  // namespace mm::study

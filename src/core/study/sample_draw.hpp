// Random initial conditions for studies and sweeps. Sample i depends only on
// (seed, i): its generator is seeded from the pair, never from a shared
// stream, so any subset of samples can be run in any order, on any machine
// with the same build, and give the same values.
#pragma once

#include <cstdint>
#include <random>

#include "core/spec/run_spec.hpp"
#include "core/spec/scenario.hpp"

namespace mm::study {

// The default distribution (docs/headless.md, "What a sample draws").
struct SampleSpec {
  double margin = 0.2;         // [rad or m] every drawn q has d(q, F^c) >= margin
  double target_radius = 4.0;  // [m] target uniform in the disc of this radius ...
                               // ... centred on the scenario's platform position (x, y)
};

// The generator of sample `index`; stream 0 draws the initial state, stream 1
// the --vary values, so adding a --vary leaves the initial states alone.
std::mt19937_64 sample_generator(std::uint64_t seed, std::uint64_t index, int stream);

// A uniform double in [0, 1) from 53 random bits (the same on every platform,
// unlike std::uniform_real_distribution, whose algorithm is unspecified).
double unit_uniform(std::mt19937_64& rng);

// Overwrites robot.initial (q, heading) and makes reference a set-point:
// q uniform in {q in F : d(q, F^c) >= margin} (each limited joint uniform in
// [min + margin, max - margin], unlimited ones in [-pi, pi), redrawn while
// A q <= b is not met with the margin), heading uniform in [-pi, pi), target
// uniform in the disc. Returns false when 10000 draws found no such q (the
// margin leaves no room); robot.initial then holds the last draw.
bool draw_initial(RobotSpec& robot, Path& reference, std::uint64_t seed, std::uint64_t index,
                  const SampleSpec& spec = {});

// A transport's sample: for each robot in turn, q and the heading drawn as
// above, then the platform placed so that the EE starts on its grasp point
// on the object path's first pose (the loader's start rule, exactly). The
// reference stays the object path; spec.target_radius is not used. False
// when some robot's q had no room (as draw_initial).
bool draw_grasping_starts(RunSpec& run, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec = {});

}  // namespace mm::study

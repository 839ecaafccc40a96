// Random initial conditions for studies: q uniform in F with a margin (F
// a box, or a box cut by A q <= b, by rejection),
// heading uniform, target uniform in a disc around the platform. Sample i
// depends only on (seed, i).
#pragma once

#include <cstdint>

#include "core/scenario/scenario.hpp"

namespace mm::testing {

struct SampleSpec {
  double margin = 0.2;         // [rad or m] kept from every joint limit
  double target_radius = 4.0;  // [m] disc around the platform position
};

Scenario draw_sample(const Scenario& base, std::uint64_t seed, std::uint64_t index,
                     const SampleSpec& spec = {});

}  // namespace mm::testing

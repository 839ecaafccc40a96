// Random initial conditions for the studies: the sweep's own distribution
// (core/study/sample_draw.hpp), returned as a new scenario. Sample i depends
// only on (seed, i).
#pragma once

#include <cstdint>

#include "core/spec/scenario.hpp"
#include "core/study/sample_draw.hpp"

namespace mm::testing {

using SampleSpec = study::SampleSpec;

Scenario draw_sample(const Scenario& base, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec = {});

}  // namespace mm::testing

// The options that define a sweep's samples, shared by `sweep` and
// `run --sample` so that a sample is replayed with the same arguments:
// SCENARIO, --set, --vary, --seed, --duration, --margin, --target-radius.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/study/sweep_spec.hpp"

namespace mm::headless {

// The value options above, without "--" (add them to the command's own).
const std::vector<std::string>& sample_options();

// samples: the sweep's --samples (run --sample passes index + 1).
study::SweepSpec sweep_spec_from(const Args& a, long samples);

// A non-negative whole number (e.g. --seed, --sample); InputError naming the option.
std::uint64_t get_index(const Args& a, const std::string& name, std::uint64_t fallback);

}  // namespace mm::headless

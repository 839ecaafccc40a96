// --vary KEY=LO:HI: a scenario key drawn uniformly in [LO, HI] for each
// sample and applied like --set, so that it obeys the file's rules.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::study {

struct VaryRange {
  std::string key;  // dotted scenario key, as for --set
  double lo = 0.0, hi = 0.0;
  std::string text;  // the argument as given, for messages and the sweep header
};

// Parses "KEY=LO:HI" (finite LO <= HI); throws InputError naming --vary and the rule.
VaryRange parse_vary(std::string_view arg);

// The keys a sweep draws itself (initial joints, heading, the target; in a
// transport each robot's joints and platform): --vary or --set on them
// would be overwritten, so they are refused.
bool is_drawn_key(std::string_view key);

// Sample `index`'s values, one per range in order, from stream 1 of its generator.
std::vector<double> draw_vary(const std::vector<VaryRange>& ranges, std::uint64_t seed, std::uint64_t index);

// "KEY=VALUE" overrides for drawn values, each printed so that it reads back exactly.
std::vector<Override> vary_overrides(const std::vector<VaryRange>& ranges, const std::vector<double>& values);

// Shortest text that reads back to exactly v ("nan", "inf", "-inf" for those).
std::string exact_number(double v);

}  // namespace mm::study

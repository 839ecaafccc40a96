// What a scenario that passed the loader's validation must satisfy, checked
// by the fuzz targets: a violation is a bug in the loader, not bad input.
#pragma once

#include <string>

#include "core/spec/scenario.hpp"

namespace mm::fuzz {

// Empty when the scenario is sound; otherwise what is wrong. Checks that
// every number is finite (joint limits may be +-inf, never NaN), the joint
// count and vector sizes, and that a short run stays finite.
std::string check_loaded_scenario(const Scenario& s);

// Aborts with the message on stderr (libFuzzer then saves the input).
[[noreturn]] void report_bug(const std::string& what);

}  // namespace mm::fuzz

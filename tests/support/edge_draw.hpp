// Parameter sets near the edge of what the loader accepts, drawn as --set
// overrides on a robot (tests/core/control/parameter_edge_test.cpp, and
// the fixes of refused ones, tests/core/spec/condition_fixes_test.cpp):
// dtau^t up to 0.4 s, eps^e' barely above eps^e, rho' up to 0.999 rho,
// joint ranges that hug q*, fast joints; on paper_3r, pr_arm,
// prismatic_4 and "mix8", an 8-joint R/P mix.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::testing {

Scenario base_of(const std::string& name);
Scenario load_with(const std::string& name, const std::vector<Override>& sets, LoadFor load_for = LoadFor::Run);
// 17 significant digits: a --set value that reads back exactly.
std::string num(double v);
// One parameter set near the edges, as --set overrides on `base`.
std::vector<Override> draw_edge(const Scenario& base, std::mt19937_64& rng);

}  // namespace mm::testing

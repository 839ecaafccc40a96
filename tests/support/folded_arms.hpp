// The two arms whose EE can sit on the first joint's axis, folded at t = 0
// (docs/controller.md, "f = 0"): the PR arm with its slide at 0 (and
// allowed below it), and a 2R arm of equal links folded at q2 = pi. For the
// folded-arm law's tests (mode_laws_test) and whole runs (simulation_test).
#pragma once

#include "core/io/scenario_loader.hpp"

namespace mm::testing {

inline constexpr const char* kFolded2R = R"(
name = "2R folded at q2 = pi"
[platform]
x = 0.0
y = 0.0
theta = 0.0
[[joints]]
type = "revolute"
length = 0.7
q0 = 0.0
q_star = 0.0
[[joints]]
type = "revolute"
length = 0.7
q0 = 3.141592653589793
q_star = 1.5
[target]
x = 1.5
y = 0.8
[sim]
duration = 60.0
)";

// prismatic: the PR arm; else the 2R arm.
inline Scenario folded_robot(bool prismatic) {
  return prismatic ? load_scenario_arg("pr_arm", {{"joints.2.min", "-0.5"}, {"joints.2.q0", "0.0"}})
                   : load_scenario_text(kFolded2R, "folded_2r");
}

}  // namespace mm::testing

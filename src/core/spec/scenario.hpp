// A single-robot scenario file (scenario_loader.hpp): one robot with its own
// reference, clock and surroundings. The run of it is the N = 1 RunSpec
// (single_robot_run in spec/run_spec.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/path/reference.hpp"
#include "core/spec/robot_spec.hpp"
#include "core/spec/sim_params.hpp"
#include "core/spec/world_spec.hpp"

namespace mm {

struct Scenario : RobotSpec {
  std::string name;    // human-readable title
  std::string source;  // file it came from, or "<built-in paper_3r>"
  Path path;           // reference: set-point ([target]) or [path]
  SimParams sim;
  WorldSpec world;  // [[props]], [[walls]], [push]
  // The failed warning conditions (control/conditions.hpp), each a message
  // that names the file, line, key and rule. The front ends print each once
  // on stderr; --strict refuses them.
  std::vector<std::string> warnings;
};

}  // namespace mm

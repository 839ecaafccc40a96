// Everything a run needs, loaded from one TOML file (scenario_loader.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/control/params.hpp"
#include "core/model/robot.hpp"
#include "core/model/state.hpp"
#include "core/spec/world_spec.hpp"
#include "core/path/reference.hpp"

namespace mm {

struct SimParams {
  double dt = 0.001;         // fixed step [s]
  double duration = 20.0;    // simulated time [s]
  double tolerance = 0.001;  // converged: ||p_e - p_ref|| <= tolerance in e [m]
};

struct Scenario {
  std::string name;    // human-readable title
  std::string source;  // file it came from, or "<built-in paper_3r>"
  Robot robot;
  State initial;  // platform pose and q0
  ControllerParams controller;
  Path path;  // reference: set-point ([target]) or [path]
  SimParams sim;
  WorldSpec world;  // body outline, [[props]], [[walls]]
  // The failed warning conditions (control/conditions.hpp), each a message
  // that names the file, line, key and rule. The front ends print each once
  // on stderr; --strict refuses them.
  std::vector<std::string> warnings;
};

}  // namespace mm

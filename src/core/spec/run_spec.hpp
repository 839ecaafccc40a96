// One run as data: N >= 1 robots on one clock. Each robot is a scenario of
// its own (model, initial state, controller parameters, body and, when it
// runs alone, its reference path and world). With a transport, the robots
// carry one object: each one's reference is its grasp point on the object's
// pose path, and they share the path's rate (sim/run.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/spec/transport_spec.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

struct RunSpec {
  std::string name;
  std::string source;                      // the file, or "<built-in paper_3r>"
  std::vector<Scenario> robots;            // 1 .. kMaxCoopRobots
  std::optional<TransportSpec> transport;  // cooperative transport; then 2 or more robots
  SimParams sim;                           // shared by every robot (each robots[i].sim equals it)
  bool cooperative() const { return transport.has_value(); }
  int num_robots() const { return static_cast<int>(robots.size()); }
};

// The N = 1 run of a single-robot scenario.
RunSpec single_robot_run(const Scenario& scenario);

}  // namespace mm

// One run as data: N >= 1 robots on one clock, each with its reference.
// A robot is a RobotSpec (model, initial state, controller parameters,
// body). With a transport, the robots carry one object: each one's
// reference is its grasp point on the object's pose path, and they share
// the path's rate (sim/run.hpp). A single-robot scenario is the N = 1 run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/path/reference.hpp"
#include "core/spec/robot_spec.hpp"
#include "core/spec/scenario.hpp"
#include "core/spec/sim_params.hpp"
#include "core/spec/transport_spec.hpp"
#include "core/spec/world_spec.hpp"

namespace mm {

struct RunSpec {
  std::string name;
  std::string source;             // the file, or "<built-in paper_3r>"
  std::vector<RobotSpec> robots;  // 1 .. kMaxCoopRobots
  // references[i] is robots[i]'s: a set-point or a path of its own. In a
  // transport the grasp point transport->grasps[i] on the shared object
  // path takes its place (sim/transport.hpp); only this Path's speed, the
  // object path's, is read, as the rate ds/dt.
  std::vector<Path> references;
  std::optional<TransportSpec> transport;  // cooperative transport; then 2 or more robots
  SimParams sim;                           // shared by every robot
  WorldSpec world;                         // props, walls, push: a single robot's only
  // The failed warning conditions, each naming the file, key and rule
  // (spec/scenario.hpp); the front ends print them, --strict refuses them.
  std::vector<std::string> warnings;

  bool cooperative() const { return transport.has_value(); }
  int num_robots() const { return static_cast<int>(robots.size()); }
};

// The N = 1 run of a single-robot scenario, and back: the scenario of an
// N = 1 run without a transport (its Save, its Box2D world).
RunSpec single_robot_run(const Scenario& scenario);
Scenario single_robot_scenario(const RunSpec& run);

}  // namespace mm

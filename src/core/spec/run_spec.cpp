#include "core/spec/run_spec.hpp"

#include <cassert>

namespace mm {

RunSpec single_robot_run(const Scenario& scenario) {
  RunSpec spec;
  spec.name = scenario.name;
  spec.source = scenario.source;
  spec.robots = {static_cast<const RobotSpec&>(scenario)};
  spec.references = {scenario.path};
  spec.sim = scenario.sim;
  spec.world = scenario.world;
  spec.warnings = scenario.warnings;
  return spec;
}

Scenario single_robot_scenario(const RunSpec& run) {
  assert(run.num_robots() == 1 && !run.cooperative());
  Scenario s;
  static_cast<RobotSpec&>(s) = run.robots.front();
  s.name = run.name;
  s.source = run.source;
  s.path = run.references.front();
  s.sim = run.sim;
  s.world = run.world;
  s.warnings = run.warnings;
  return s;
}

}  // namespace mm

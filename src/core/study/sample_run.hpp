// One sweep sample run to its end: the simulation and the run monitor only.
// No Box2D world and no trace: neither changes the controller's result
// (sweep_command_test compares a row with `run --sample` and both).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/types.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/study/sweep_spec.hpp"

namespace mm::study {

struct SampleResult {
  long index = 0;
  bool rejected = false;
  std::string reason;               // rejected: the rule the drawn values broke
  std::vector<double> vary_values;  // one per --vary range
  int n = 0;                        // joints
  VecQ q0;                          // drawn initial joints [rad or m]
  double theta0 = 0.0;              // drawn heading [rad]
  Vec2 target = Vec2::Zero();       // drawn target [m]
  RobotSummary summary;             // wall_s: this sample's wall time
  bool finite = true;               // false: the state became non-finite (the run stops there)
  bool viol_rho = false;            // (10): max ||J^+|| in e > rho
  bool viol_eps_e = false;          // (11): min d(q, F^c) < eps^e
  bool viol_ee_hold = false;        // EE drift in an m/p stretch > kEeHoldTolerance
};

// The run lasts `duration` [s] if given, else the sample's sim.duration.
SampleResult run_sample(const SampleSetup& setup, std::optional<double> duration);

// Fills the violation flags of r from its summary and scenario's bounds.
void flag_violations(const Scenario& s, SampleResult& r);

}  // namespace mm::study

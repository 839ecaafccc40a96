// One sweep sample run to its end: the run and its monitor only. No Box2D
// world and no trace: neither changes the controller's result
// (sweep_command_test compares a row with `run --sample` and both).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <functional>

#include "core/model/types.hpp"
#include "core/sim/run_monitor.hpp"
#include "core/study/sweep_spec.hpp"

namespace mm::study {

// What the sweep drew for one robot.
struct RobotDraw {
  int n = 0;                     // joints
  VecQ q0;                       // drawn initial joints [rad or m]
  double theta0 = 0.0;           // drawn heading [rad]
  Vec2 platform = Vec2::Zero();  // initial platform position [m] (drawn placement in a transport)
  Vec2 target = Vec2::Zero();    // drawn target [m]; one robot only
};

struct SampleResult {
  long index = 0;             // the row (= the sample without --compare)
  long sample = 0;            // the drawn sample
  std::string compare_value;  // --compare: this row's value
  bool rejected = false;
  std::string reason;               // rejected: the rule the drawn values broke
  std::vector<double> vary_values;  // one per --vary range
  std::vector<RobotDraw> robots;    // one per robot of the run
  RunSummary summary;               // wall_s: this sample's wall time
  bool finite = true;               // false: the state became non-finite (the run stops there)
};

// The drawn values of a sample's run, robot by robot.
std::vector<RobotDraw> robot_draws(const RunSpec& run);

// The run lasts `duration` [s] if given, else the run's sim.duration.
// early_stop: stop once the run has settled (settle_detector.hpp); every
// column of the sample's row but steps and wall_s is then the same as
// without it (the summary's step counts, of breaches too, are not).
// drive (may be empty): called with robot 0 before the run, to plug in an
// e law of the caller's (Simulation::set_e_desired; the Python module's
// sweep); the run then starts again from t = 0, its first mode chosen with it.
SampleResult run_sample(const SampleSetup& setup, std::optional<double> duration, bool early_stop = false,
                        const std::function<void(Simulation&)>& drive = {});

}  // namespace mm::study

// When a sweep's sample may stop early without changing its row: the run
// has reached an exact fixed point of its step, so every later step would
// repeat the last one bit for bit (docs/headless.md, "Early stop").
//
// The step of a run is a deterministic function of what the detector
// compares (each robot's state, kinematics, mode, path rate and pending
// controls, over two consecutive observations) and of three things it does
// not: the path parameter s, the step count, and the time told to a
// caller's e law. s only reaches the robots through their references,
// which no longer move once finished (a set-point, an open path past its
// end, an object path past its end; s never decreases). The step count
// only picks between fresh and carried-over kinematics
// (Simulation::kFreshKinematicsEvery), so the hold spans both kinds of
// step. A caller's e law may depend on time: such a run never settles here.
#pragma once

#include <vector>

#include "core/sim/run.hpp"

namespace mm {

class SettleDetector {
 public:
  // Consecutive observations equal to the one before them after which the
  // run is settled: with F = kFreshKinematicsEvery, F + 2 of them give F + 1
  // consecutive steps whose whole input (this observation and the last)
  // equals their predecessor's, and among them a fresh-kinematics step and
  // a carried-over one, so neither kind of step can change anything again.
  static constexpr long kHoldSteps = Simulation::kFreshKinematicsEvery + 2;

  explicit SettleDetector(const Run& run);
  // Call after every step; true once the run has settled (and from then on).
  bool observe(const Run& run);
  // Observations in a row equal to their predecessor.
  long unchanged_steps() const { return unchanged_; }

 private:
  struct RobotSnapshot {
    State state;
    Controls controls;
    ModeState mode;
    double path_rate = 0.0;
    Kinematics kin;
  };
  std::vector<RobotSnapshot> last_;
  bool rest_known_ = false;  // last_[i] holds all of the last observation, not its state only
  bool eligible_ = true;     // false: a caller's e law (time-dependent)
  long unchanged_ = 0;
};

}  // namespace mm

// Watches a whole run and checks the paper's guarantees from the outside:
// it recomputes the kinematics from the state (compute_kinematics, itself
// tested against finite differences and an independent forward kinematics),
// computes d(q, F^c) itself, keeps its own table of allowed sequences and
// its own account of where each transition stands, and never asks the
// controller whether a guarantee applies or calls its rules.
#pragma once

#include <string>
#include <vector>

#include "core/sim/simulation.hpp"

namespace mm::testing {

struct Violation {
  double t;
  std::string what;
};

class GuaranteeChecker {
 public:
  // Documented continuity bound: consecutive controls differ by at most
  // L dt with L = 3 U_max / dtau^t (docs/controller.md, "The laws in short").
  GuaranteeChecker(const RobotSpec& robot, const SimParams& sim);
  explicit GuaranteeChecker(const Scenario& scenario) : GuaranteeChecker(scenario, scenario.sim) {}

  // Call on the initial state and after every step.
  void observe(const Simulation& sim);

  const std::vector<Violation>& violations() const { return violations_; }
  std::string report(size_t max_lines = 5) const;

  // Worst values seen, for messages and summaries.
  double max_jpinv_guarded = 0.0;  // over e and first halves of t from e
  double min_d_feas = 1e300;
  double max_drift_mp = 0.0;          // EE displacement within one m/p stretch [m]
  double max_jump = 0.0;              // largest |u(k+1) - u(k)| component
  double max_transition_error = 0.0;  // | duration of t - 2 dtau | [s]
  std::vector<char> sequence;         // modes in order of their intervals
  // The shortest e interval after m -> t -> e that ended [s] (1e300: none),
  // and the smallest margin of the checker's own dwell bound at the states
  // of such intervals (below).
  double shortest_e_after_m = 1e300;
  double min_dwell_margin = 1e300;

 private:
  void fail(double t, std::string what);

  RobotSpec robot_;
  double dt_;
  std::vector<Violation> violations_;
  double jump_limit_ = 0.0;
  bool first_ = true;
  Mode last_mode_ = Mode::E;
  Mode t_from_ = Mode::E, t_to_ = Mode::E;
  double t_start_ = 0.0;
  bool still_ = false;
  Vec2 still_origin_ = Vec2::Zero();
  Controls last_u_;
  double last_s_ = 0.0;
  // Dwell in e: whether the e under way began after m -> t -> e, and when.
  bool e_after_m_ = false;
  double e_start_ = 0.0;
  Mode before_t_ = Mode::E;
};

}  // namespace mm::testing

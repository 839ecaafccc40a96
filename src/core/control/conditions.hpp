// The load-time conditions on the parameters, evaluated for a given robot
// (docs/controller.md, "Load-time conditions", derives each one). Every
// front end reads this one list: the loaders refuse a failed error and show
// every failed warning (--strict refuses those too), the sweep refuses a
// drawn sample, and the window shows each condition live with its numbers.
#pragma once

#include <string>
#include <vector>

#include "core/control/params.hpp"
#include "core/model/robot.hpp"
#include "core/model/state.hpp"

namespace mm {

// Error: a guarantee relies on it, so a failed one is refused. Warning: the
// run keeps every guarantee, but does not do what the value says (e.g. an
// unreachable delta^p is replaced by a reachable threshold).
enum class Severity { Error, Warning };

struct Condition {
  std::string key;  // scenario key it is reported against, e.g. "controller.rho_switch"
  // Every other key the rule reads: a message names the one the user set
  // (an override) when it is among them, else `key`.
  std::vector<std::string> related;
  std::string rule;    // the rule in words, e.g. "rho' < rho"
  std::string detail;  // the numbers, e.g. "rho' = 6 >= rho = 5"
  bool ok = true;
  Severity severity = Severity::Error;
  bool about_q0 = false;  // reads the initial state only (the window checks the live state instead)
};

// dt: the simulation step [s]; duration: the run's length [s]. initial:
// the state at t = 0 (for q0).
std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& params, const State& initial,
                                        double dt, double duration);

// L_J [m]: a Lipschitz constant of sigma_min(J(q)) in q (Euclidean norm),
// over the joints' whole ranges, with joint 1 left out (it turns J as a
// whole and leaves its singular values alone). Correct for prismatic
// joints: their columns are unit vectors that turn by 1 rad per rad of a
// revolute joint before them, whatever the reach. +inf when a prismatic
// joint before a tip has no limits (its reach is unbounded).
double sigma_min_lipschitz(const Robot& robot);

}  // namespace mm

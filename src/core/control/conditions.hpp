// The paper's conditions on the parameters, evaluated for a given robot.
// The loader turns failed errors into InputError; the window shows each one
// live with its numbers.
#pragma once

#include <string>
#include <vector>

#include "core/control/params.hpp"
#include "core/model/robot.hpp"
#include "core/model/state.hpp"

namespace mm {

enum class Severity { Error, Warning };

struct Condition {
  std::string key;     // scenario key it is reported against, e.g. "controller.rho_switch"
  std::string rule;    // the rule in words, e.g. "rho' < rho"
  std::string detail;  // the numbers, e.g. "rho' = 6 >= rho = 5"
  bool ok = true;
  Severity severity = Severity::Error;
};

// dt: the simulation step [s]. initial: the state at t = 0 (for q0).
std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& params,
                                        const State& initial, double dt);

}  // namespace mm

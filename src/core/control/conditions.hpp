// The load-time conditions on the parameters, evaluated for a given robot
// (docs/controller.md, "Load-time conditions", derives each one). Every
// front end reads this one list: the loaders refuse a failed error and show
// every failed warning (--strict refuses those too), the sweep refuses a
// drawn sample, and the window shows each condition live with its numbers.
#pragma once

#include <limits>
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

// One change that makes a failed condition pass, every other key unchanged
// (core/spec/condition_fixes.hpp finds them).
struct Fix {
  std::string key;    // "controller.delta_m_switch", "joints.2.max", "joints.1.q_star"
  double from = 0.0;  // the value in force
  double to = 0.0;    // a passing value, strictly inside the rule, rounded inward
  bool flag = false;  // a true/false key: `to` is 1 or 0
};

struct Condition {
  // Which rule, the same from one evaluation to the next ("dwell_distance").
  std::string id;
  std::string key;  // scenario key it is reported against, e.g. "controller.rho_switch"
  // Every other key the rule reads: a message names the one the user set
  // (an override) when it is among them, else `key`.
  std::vector<std::string> related;
  std::string rule;    // the rule in words, e.g. "rho' < rho"
  std::string detail;  // the numbers, e.g. "rho' = 6 >= rho = 5"
  bool ok = true;
  Severity severity = Severity::Error;
  bool about_q0 = false;  // reads the initial state only (the window checks the live state instead)
  // For people: the part of the robot it is about ("joint 2 (prismatic,
  // joints.2)", "q*", "the thresholds") and one sentence of what it means.
  std::string about;
  std::string meaning;
  // The measured value and its bound (NaN where the rule has no one pair),
  // and the margin: > 0 when it passes, in the value's unit.
  double value = std::numeric_limits<double>::quiet_NaN();
  double bound = std::numeric_limits<double>::quiet_NaN();
  double margin = std::numeric_limits<double>::quiet_NaN();
  // Filled by suggest_fixes (core/spec/condition_fixes.hpp), not here.
  std::vector<Fix> fixes;
};

// "joint 2 (prismatic, joints.2)": a joint by its number from 1, its type
// and its keys' index.
std::string joint_name(const Robot& robot, int i);

// dt: the simulation step [s]; duration: the run's length [s]. initial:
// the state at t = 0 (for q0).
std::vector<Condition> check_conditions(const Robot& robot, const ControllerParams& params, const State& initial,
                                        double dt, double duration);

// The shortest e interval that begins after m -> t -> e, for each group of
// the rules of (12) that can end it (docs/controller.md, "Dwell time in
// e"): from the first state in e to the first state out of it [s]. A bound
// <= 0 promises nothing. dt: the simulation step [s].
struct DwellBound {
  // d(q, F^c) <= eps^e', and with predictive_switch the distance ahead <=
  // eps^e: exact for the model (each plane at its full speed).
  double distance = 0.0;
  // The plane that sets `distance`: a joint (0-based) and its side, or a
  // row of A q <= b.
  int joint = -1;
  bool at_max = false;
  int constraint = -1;
  // That plane at q*: its distance [rad or m], its speed bound U_i and the
  // distance at which the distance rules fire there [rad or m].
  double plane_distance = 0.0;
  double plane_speed = 0.0;
  double plane_threshold = 0.0;
  // ||J^+|| >= rho': sufficient only (L_J holds over the whole range).
  double sigma = 0.0;
  // With predictive_switch, the predicted ||J^+|| >= rho (its rate bounded
  // by L_J too, so looser still); 0 without predictive_switch.
  double sigma_ahead = 0.0;
};
DwellBound dwell_bound(const Robot& robot, const ControllerParams& params, double dt);

// L_J [m]: a Lipschitz constant of sigma_min(J(q)) in q (Euclidean norm),
// over the joints' whole ranges, with joint 1 left out (it turns J as a
// whole and leaves its singular values alone). Correct for prismatic
// joints: their columns are unit vectors that turn by 1 rad per rad of a
// revolute joint before them, whatever the reach. +inf when a prismatic
// joint before a tip has no limits (its reach is unbounded).
double sigma_min_lipschitz(const Robot& robot);

}  // namespace mm

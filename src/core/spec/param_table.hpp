// The one list of the scenario's scalar parameters: every [controller] and
// [sim] key, once. The file reader and writer, --set and --vary, the
// window's panel and the generated key reference (mmsim-headless keys) all
// read it, so a key added here is read, saved, edited and documented.
// Adding a controller key: a member in ControllerParams (control/params.hpp),
// a row here, and its use in the law.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/control/params.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

// Where a parameter sits in the panel and the key reference.
enum class ParamGroup { Switching, Laws, Bounds, Sim };

enum class ParamType {
  Number,       // double, > 0
  Flag,         // bool
  JointNumbers  // one number > 0, or an array with one per joint (u_q_max)
};

struct ParamInfo {
  std::string_view section;  // "controller" or "sim"
  std::string_view name;     // key under the section, e.g. "rho_switch"
  std::string_view symbol;   // the docs' notation, e.g. "ρ'"
  std::string_view label;    // the window's ASCII notation, e.g. "rho'"
  std::string_view unit;     // "" for none, e.g. "m", "s", "1/s", "rad/s"
  ParamType type;
  ParamGroup group;
  std::string_view meaning;  // one or two sentences: the panel's tooltip and the docs
  // The heading of docs/controller.md that explains it, e.g. "Switching";
  // "" for a run setting the controller does not read.
  std::string_view doc;
  // Exactly one of these is set, by type (JointNumbers: joint_numbers).
  double ControllerParams::*controller_number = nullptr;
  double SimParams::*sim_number = nullptr;
  bool ControllerParams::*controller_flag = nullptr;
  VecQ ControllerParams::*joint_numbers = nullptr;

  std::string key() const { return std::string(section) + "." + std::string(name); }
  // A Number row's value.
  double value(const ControllerParams& c, const SimParams& s) const {
    return controller_number ? c.*controller_number : s.*sim_number;
  }
};

// Every row, in the order of the file, the panel and the docs.
std::span<const ParamInfo> param_table();
// The row for "controller.rho_switch" style keys; nullptr if none.
const ParamInfo* find_param(std::string_view key);
std::string_view group_name(ParamGroup g);

// The rule every Number and JointNumbers value obeys, as the loader words it.
inline constexpr std::string_view kParamNumberRule = "must be > 0";
inline bool param_number_ok(double v) { return v > 0.0 && v < 1e300; }  // false for NaN and inf too

// The rows' value rules on live edits (the window's panel): one failed
// Condition (key "controller.k_e", rule "must be > 0") per bad value.
std::vector<Condition> check_param_values(const ControllerParams& c, int n_joints);
// The same for [sim]: every value > 0, and at most kMaxSteps steps in a run
// (the loader's rule, core/io/read_sim.cpp).
std::vector<Condition> check_sim_values(const SimParams& sim);

// u_q_max when a scenario gives none [rad/s or m/s].
inline constexpr double kDefaultJointRate = 2.0;

}  // namespace mm

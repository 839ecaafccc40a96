// Undo and redo of the parameter edits applied in the window (Ctrl+Z,
// Ctrl+Shift+Z, the panel's buttons), and "reset to file" as one more
// edit. An entry is a robot's whole parameter set in force: its controller
// parameters and its joint limits and linear constraints, so that undoing
// puts back exactly what ran before, and each entry passed the panel's
// validation when it was applied. It also holds the run's [sim], so that a
// clock edit (which restarts the run) is undone like any other.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/control/params.hpp"
#include "core/model/robot.hpp"
#include "core/spec/sim_params.hpp"

namespace mm::app {

struct ParamSet {
  int robot = 0;  // 0-based
  ControllerParams params;
  Robot limits;   // the robot with the limits and constraints in force
  SimParams sim;  // the run's clock, every robot's; a new one restarts the run
};

// What putting `to` in force in place of `from` changes, for the status
// line of undo and redo: "rho' 3.5 -> 4, q2 min -2.094 -> -1.5", at most
// three changes and then "and N more"; "nothing" when they are equal.
std::string describe_change(const ParamSet& from, const ParamSet& to);

class EditHistory {
 public:
  // Before an edit is applied: `before` is what was in force. Drops the redo list.
  void applied(const ParamSet& before);
  // What is in force now for a robot.
  using InForce = std::function<ParamSet(int robot)>;
  // The set to put back; what is in force for its robot becomes redoable.
  // nullopt when there is nothing to undo.
  std::optional<ParamSet> undo(const InForce& in_force);
  // The reverse of undo.
  std::optional<ParamSet> redo(const InForce& in_force);
  // A new scenario (Open): no history across it.
  void clear();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

 private:
  // At most this many edits are kept (the oldest go first).
  static constexpr std::size_t kDepth = 100;
  std::vector<ParamSet> undo_, redo_;
};

}  // namespace mm::app

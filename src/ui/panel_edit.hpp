// A live edit in the panel applies only when the whole parameter set still
// passes the loader's rules: the value rules of the parameter table, the
// joint limits' min < max, and the load-time conditions (control/
// conditions.hpp). A rejected edit does not linger in its field: the drafts
// go back to what the simulation runs, and the rule it broke is kept for the
// field to show in red. So the panel only ever shows the values that run,
// and one bad value never blocks the next edit.
#pragma once

#include <string>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/sim/run.hpp"
#include "ui/panel.hpp"

namespace mm::ui {

// min < max for every joint with both limits, worded as the loader words it.
std::vector<Condition> check_joint_limits(const Robot& robot);

// m.draft and m.draft_robot hold the candidate: the running set with the
// field `key` changed to the text `shown`. Validates it; on success returns
// true (the caller applies the drafts) and clears m.rejected_key; on failure
// resets the drafts to the running set (of robot m.robot), sets m.rejected_key = key and
// m.rejected_message to "KEY = VALUE not applied: RULE (NUMBERS)", and
// returns false.
bool accept_edit(const Run& run, PanelModel& m, const std::string& key, const std::string& shown);

}  // namespace mm::ui

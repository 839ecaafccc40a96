#include <string_view>
#include <vector>

#include "core/spec/param_table.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

void read_sim(const TableReader& root, Scenario& out) {
  const TableReader sim = root.child_or_empty("sim");
  // Every [sim] key is a number > 0, from the parameter table.
  std::vector<std::string_view> known;
  for (const ParamInfo& k : param_table()) {
    if (k.section == "sim") known.push_back(k.name);
  }
  sim.check_keys(known);
  for (const ParamInfo& k : param_table()) {
    if (k.section == "sim") out.sim.*k.sim_number = sim.positive(k.name, out.sim.*k.sim_number);
  }
  // A run is counted in steps (a long): keep it countable and finishable.
  if (out.sim.duration / out.sim.dt > kMaxSteps) {
    sim.fail_key(sim.has("duration") ? "duration" : "dt",
                 "duration / dt = " + number_text(out.sim.duration / out.sim.dt) + " steps; at most " +
                     number_text(kMaxSteps) + " are supported");
  }
}

}  // namespace mm::scenario_io

#include <string_view>
#include <vector>

#include "core/scenario/sections.hpp"

namespace mm::scenario_io {

namespace {

// Every [sim] key is a number that must be > 0; adding one is one line here.
struct SimKey {
  std::string_view name;
  double SimParams::*field;
};

constexpr SimKey kSimKeys[] = {
    {"dt", &SimParams::dt},
    {"duration", &SimParams::duration},
    {"tolerance", &SimParams::tolerance},
};

}  // namespace

void read_sim(const TableReader& root, Scenario& out) {
  const TableReader sim = root.child_or_empty("sim");
  std::vector<std::string_view> known;
  for (const SimKey& k : kSimKeys) known.push_back(k.name);
  sim.check_keys(known);
  for (const SimKey& k : kSimKeys) out.sim.*k.field = sim.positive(k.name, out.sim.*k.field);
  // A run is counted in steps (a long): keep it countable and finishable.
  if (out.sim.duration / out.sim.dt > kMaxSteps) {
    sim.fail_key(sim.has("duration") ? "duration" : "dt",
                 "duration / dt = " + number_text(out.sim.duration / out.sim.dt) +
                     " steps; at most " + number_text(kMaxSteps) + " are supported");
  }
}

}  // namespace mm::scenario_io

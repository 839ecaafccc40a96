#include "world/monitored_run.hpp"

namespace mm {

namespace {

std::optional<RunWorld> world_for(const RunSpec& spec) {
  if (!RunWorld::changes_results(spec)) return std::nullopt;
  return std::optional<RunWorld>(std::in_place, spec);
}

}  // namespace

MonitoredRun::MonitoredRun(const RunSpec& spec)
    : world_(world_for(spec)), stepper_(spec, world_ ? &*world_ : nullptr) {}

void MonitoredRun::reset() {
  Run& run = stepper_.run();
  if (!run.spec().cooperative()) run.robot(0).replace(run.spec().robots.front(), run.spec().references.front());
  stepper_.reset();
  // A fresh world, as at the start (Box2D's contact state included), in
  // the same place: the stepper's pointer to it stays valid.
  if (world_) world_.emplace(run.spec());
}

}  // namespace mm

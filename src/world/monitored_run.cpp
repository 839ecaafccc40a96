#include "world/monitored_run.hpp"

namespace mm {

namespace {

bool has_world(const RunSpec& spec) {
  return !spec.cooperative() && (!spec.world.props.empty() || !spec.world.walls.empty());
}

}  // namespace

MonitoredRun::MonitoredRun(const RunSpec& spec) : run_(spec) { start(); }

void MonitoredRun::reset() {
  // A [push] task or set_target() moved robot 0's set-point in its own copy
  // of the path: the run starts over from the spec's.
  if (!run_.spec().cooperative()) run_.robot(0).replace(run_.spec().robots.front(), run_.spec().references.front());
  run_.reset();
  start();
}

void MonitoredRun::start() {
  world_.reset();
  push_.reset();
  if (has_world(run_.spec())) {
    world_.emplace(run_.spec().robots.front(), run_.spec().world);
    // [push] moves the target from the prop's pose (it has a prop, so a world).
    push_ = PushTask::from(run_.spec().world);
  }
  monitor_.emplace(run_);
  monitor_->observe(run_);
}

void MonitoredRun::step() {
  run_.step();
  if (world_) world_->advance(run_.robot(0));
  if (push_) push_->update(run_.robot(0), *world_);
  monitor_->observe(run_);
}

RunSummary MonitoredRun::summary() const {
  RunSummary summary = monitor_->summary();
  if (world_) summary.robots.front().wall_overlap_steps = world_->snapshot().overlap_steps;
  if (push_) {
    push_->report(*world_, summary.robots.front());  // clears converged unless the prop got to its goal
    summary.converged = summary.robots.front().converged;
  }
  return summary;
}

}  // namespace mm

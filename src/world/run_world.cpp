#include "world/run_world.hpp"

namespace mm {

RunWorld::RunWorld(const RunSpec& spec) {
  if (spec.cooperative()) {
    transport_.emplace(spec);
  } else {
    single_.emplace(spec.robots.front(), spec.world);
    push_ = PushTask::from(spec.world);
  }
}

void RunWorld::advance(Run& run) {
  if (transport_) {
    transport_->advance(run);
    return;
  }
  single_->advance(run.robot(0));
  if (push_) push_->update(run.robot(0), *single_);
}

void RunWorld::reset(const Run& run) {
  if (transport_) {
    transport_->reset(run);
    return;
  }
  single_->reset(run.robot(0));
  push_ = PushTask::from(run.spec().world);
}

bool RunWorld::changes_results(const RunSpec& spec) {
  return !spec.cooperative() && (!spec.world.props.empty() || !spec.world.walls.empty());
}

void RunWorld::add_results(RunSummary& summary) const {
  if (!single_) return;
  summary.robots.front().wall_overlap_steps = single_->snapshot().overlap_steps;
  if (push_) {
    push_->report(*single_, summary.robots.front());  // clears converged unless the prop got to its goal
    summary.converged = summary.robots.front().converged;
  }
}

std::optional<WorldSnapshot> RunWorld::snapshot() const {
  if (!single_) return std::nullopt;
  return single_->snapshot();
}

std::optional<Pose2> RunWorld::object_pose() const {
  if (!transport_) return std::nullopt;
  const BodyPose body = transport_->object_pose();
  return Pose2{body.position, body.angle};
}

}  // namespace mm

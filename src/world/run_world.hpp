// The Box2D world of a run, whatever its robots: one robot's World (with
// its props, walls and [push] task), or a transport's CoopWorld (every robot
// and the object they hold). Front ends step it after each Run::step(), so
// the loop that drives a world is written once. The model stays the truth.
#pragma once

#include <optional>

#include "core/sim/run.hpp"
#include "world/coop_world.hpp"
#include "world/push_task.hpp"
#include "world/world.hpp"

namespace mm {

class RunWorld {
 public:
  // spec: one robot, or a transport.
  explicit RunWorld(const RunSpec& spec);

  // Right after each run.step(): the bodies onto the model's poses, and a
  // [push] task's target from its prop.
  void advance(Run& run);
  // Back to the run's current poses at rest (after run.reset()); a new
  // scenario (the window's Open) may bring another [push], or none.
  void reset(const Run& run);

  // One robot's world, or null for a transport.
  World* single() { return single_ ? &*single_ : nullptr; }
  const World* single() const { return single_ ? &*single_ : nullptr; }
  const CoopWorld* transport() const { return transport_ ? &*transport_ : nullptr; }
  std::optional<PushTask>& push() { return push_; }
  // What the scene draws: the one robot's snapshot; the object's pose.
  std::optional<WorldSnapshot> snapshot() const;
  std::optional<Pose2> object_pose() const;

 private:
  std::optional<World> single_;
  std::optional<CoopWorld> transport_;
  std::optional<PushTask> push_;
};

}  // namespace mm

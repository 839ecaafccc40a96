// The Box2D world of a run, whatever its robots: one robot's World (with
// its props, walls and [push] task), or a transport's CoopWorld (every robot
// and the object they hold). It is the stepper's hook (core/sim/stepper.hpp):
// the one loop body steps it after each Run::step(), so the loop that drives
// a world is written once. The model stays the truth.
#pragma once

#include <optional>

#include "core/sim/run.hpp"
#include "core/sim/stepper.hpp"
#include "world/coop_world.hpp"
#include "world/push_task.hpp"
#include "world/world.hpp"

namespace mm {

class RunWorld : public StepHook {
 public:
  // spec: one robot, or a transport.
  explicit RunWorld(const RunSpec& spec);
  // Whether the world changes a run's results: a single robot with props
  // or walls (robot-wall overlaps, a [push] task). Without one, `run` and
  // Python step no Box2D world at all.
  static bool changes_results(const RunSpec& spec);

  // Right after each run.step(): the bodies onto the model's poses, and a
  // [push] task's target from its prop.
  void advance(Run& run);
  // Back to the run's current poses at rest (after run.reset()); a new
  // scenario (the window's Open) may bring another [push], or none.
  void reset(const Run& run);

  // StepHook: advance, reset, and the overlap count and the push task's
  // result into a summary (push: converged only if the prop got to its goal).
  void after_step(Run& run) override { advance(run); }
  void after_reset(const Run& run) override { reset(run); }
  void add_results(RunSummary& summary) const override;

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

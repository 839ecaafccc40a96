// The Box2D world of a cooperative run: every robot as kinematic bodies
// driven onto the model's pose each step (as in World), and the carried
// object as one dynamic body held by the EEs through revolute joints at
// its grasp points. The object does not collide with the robots (they hold
// it); its pose is what the joints make of the EEs' motion, so it shows
// whether the grasp is rigid. Nothing here feeds back into the simulation.
#pragma once

#include <memory>

#include "core/sim/run.hpp"
#include "world/world.hpp"

namespace mm {

class CoopWorld {
 public:
  explicit CoopWorld(const RunSpec& scenario);
  ~CoopWorld();
  CoopWorld(CoopWorld&&) noexcept;
  CoopWorld& operator=(CoopWorld&&) noexcept;

  // Call right after each sim.step(): drives every robot's bodies onto the
  // sim's current poses over one sim.dt and steps Box2D by it.
  void advance(const Run& sim);
  // Robots and object back at the sim's current poses (the object at the
  // EE-fitted pose), at rest.
  void reset(const Run& sim);

  int num_robots() const;
  BodyPose object_pose() const;  // origin of the object frame [m], angle [rad]
  BodyPose ee_pose(int robot) const;
  BodyPose platform_pose(int robot) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mm

// A Box2D world that follows the simulation: the robot is a set of kinematic
// bodies driven onto the model's pose every step, props are dynamic bodies
// it can push, walls are static. The model stays the truth: nothing here
// feeds back into the Simulation. Box2D stays behind the pimpl, so the
// scene and the renderer see only WorldSnapshot.
#pragma once

#include <memory>
#include <optional>

#include "core/sim/simulation.hpp"
#include "core/spec/world_snapshot.hpp"

namespace mm {

// A body's frame: origin [m] and angle [rad], world frame, as Box2D holds it
// (float precision, about 1e-7 m near the origin).
struct BodyPose {
  Vec2 position = Vec2::Zero();
  double angle = 0.0;
};

class World {
 public:
  // The robot's bodies at its initial state, and its surroundings.
  World(const RobotSpec& robot, const WorldSpec& surroundings);
  explicit World(const Scenario& scenario) : World(scenario, scenario.world) {}
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // Call right after each sim.step(): drives the robot bodies onto the
  // sim's current pose over one sim.dt and steps Box2D by it.
  void advance(const Simulation& sim);
  // The same with an explicit target: platform heading theta [rad] (not
  // wrapped), the model's kinematics, and the step dt [s].
  void follow(double theta, const Kinematics& target, double dt);
  // Steps Box2D by dt [s] with the robot held still (the sim paused).
  void step_only(double dt);
  // Teleports the robot onto the sim's current pose at rest, puts the props
  // back where the scenario has them, drops any grab and the overlap count.
  void reset(const Simulation& sim);

  WorldSnapshot snapshot() const;

  // Picking (the window). prop_at: the prop under world_point [m], the one
  // whose centre is nearest if several are. grab: a spring pulls the prop's
  // point under `point` toward the drag target, starting there.
  std::optional<int> prop_at(const Vec2& world_point) const;
  void grab(int prop, const Vec2& point);
  void drag_to(const Vec2& point);
  void release();

  // Body frames. Link i's origin is the point where its material rides:
  // points[i] for a revolute link, the far end link_end[i] for a prismatic
  // one (the rod slides out through its joint); its angle is that of
  // link_dir[i]. A hand disc sits on every tip (link_end of a joint with no
  // children) with angle 0; a serial chain has one, on p_e. The operational
  // point of a tree, between its hands, is no body.
  int num_links() const;
  BodyPose platform_pose() const;
  BodyPose link_pose(int i) const;
  BodyPose ee_pose() const;  // the first hand: the EE of a serial chain
  int num_hands() const;
  BodyPose hand_pose(int h) const;
  int hand_joint(int h) const;  // the joint (0-based) whose tip hand h is on
  // Prop i's centre and angle, as Box2D has them now.
  int num_props() const;
  BodyPose prop_pose(int i) const;
  double link_length(int i) const;  // signed length of link i's shape now [m]
  double ee_radius() const;         // radius of each hand disc [m]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mm

// World's private parts: the Box2D objects and the helpers of each file.
// Included only by src/world/*.cpp, never by a public header.
#pragma once

#include <box2d/box2d.h>

#include <array>
#include <cstdint>
#include <vector>

#include "core/model/kinematics.hpp"
#include "world/world.hpp"

namespace mm {

// Who a fixture belongs to, kept in its user data (body_tags.cpp).
enum class Part : std::uint8_t { Chassis, Link, Ee, Prop, Wall };
struct PartTag {
  Part part = Part::Chassis;
  int index = 0;  // link, hand, prop or wall index; 0 for the chassis
};
b2FixtureUserData make_tag(Part part, int index);
PartTag tag_of(const b2Fixture* fixture);

// One link's fixtures, kept to reshape a prismatic link in place.
struct LinkBody {
  b2Body* body = nullptr;
  b2Fixture* box = nullptr;
  b2Fixture* cap_a = nullptr;  // round end at local x = a
  b2Fixture* cap_b = nullptr;  // round end at local x = b
  float a = 0.0f, b = 0.0f;    // the link spans local x in [a, b] (or [b, a]) [m]
};

// The robot's kinematic bodies and the pose each must take (robot_bodies.cpp).
struct RobotBodies {
  b2Body* platform = nullptr;
  std::vector<LinkBody> links;
  // A disc on every tip (a hand; the EE of a serial chain), in joint order.
  std::vector<b2Body*> hands;
  std::vector<int> hand_joint;  // the joint whose link end each hand is on
  float half_width = 0.0f;      // links' half width = cap radius [m]
  float ee_radius = 0.0f;       // hands' radius [m]
};
struct RobotTargets {
  BodyPose platform;
  std::array<BodyPose, kMaxJoints> links;
  std::array<BodyPose, kMaxJoints> hands;
};
RobotBodies build_robot(b2World& world, const Robot& robot, const BodySpec& body);
RobotTargets robot_targets(const Robot& robot, double theta, const Kinematics& k);
// Gives each prismatic link the length the kinematics say.
void fit_link_lengths(RobotBodies& bodies, const Robot& robot, const Kinematics& k);
// Velocities that land each body on its target after h [s].
void drive_robot(RobotBodies& bodies, const RobotTargets& targets, double h);
void place_robot(RobotBodies& bodies, const RobotTargets& targets);
void stop_robot(RobotBodies& bodies);

// Props and walls (props_walls.cpp).
std::vector<b2Body*> build_props(b2World& world, const std::vector<PropSpec>& specs);
void place_props(const std::vector<b2Body*>& props, const std::vector<PropSpec>& specs);
std::vector<b2Body*> build_walls(b2World& world, const std::vector<WallSpec>& specs);

// The prop's own friction coefficient applies against the robot and the
// walls; two props mix theirs as Box2D does (contact_rules.cpp).
class PropFriction : public b2ContactListener {
 public:
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
};

// Robot-wall overlaps at the current poses (overlap.cpp). Box2D makes no
// contacts between kinematic and static bodies, so they are tested here.
struct Overlaps {
  std::vector<bool> wall_hit, link_hit;
  bool chassis_hit = false, ee_hit = false;
  bool any() const;
};
void find_overlaps(const RobotBodies& robot, const std::vector<b2Body*>& walls, Overlaps& out);

struct World::Impl {
  Impl(const RobotSpec& robot, const WorldSpec& surroundings);
  // Box2D step plus the overlap test and count.
  void step(double dt);
  void teleport(double theta, const Kinematics& k);

  Robot robot;
  WorldSpec spec;
  b2World world{b2Vec2(0.0f, 0.0f)};  // top view: no gravity
  PropFriction friction;
  b2Body* ground = nullptr;  // static anchor of the mouse joint
  RobotBodies bodies;
  std::vector<b2Body*> props, walls;
  b2MouseJoint* mouse = nullptr;
  int grabbed = -1;
  Overlaps overlaps;
  long overlap_steps = 0;
};

}  // namespace mm

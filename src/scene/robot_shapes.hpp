// The robot: platform (chassis, wheels, heading arrow), links, joints with
// their ranges, the EE; and the light outline of a ghost pose.
#pragma once

#include <vector>

#include "core/model/kinematics.hpp"
#include "core/spec/robot_spec.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

// Collisions to show in red; empty when there is no world.
struct RobotHits {
  bool chassis = false;
  bool ee = false;
  const std::vector<bool>* links = nullptr;  // per link
  bool link(int i) const { return links && i < static_cast<int>(links->size()) && (*links)[i]; }
};

// Chassis and wheels (Layer::Platform), heading arrow and links as
// capsules from points[i] to link_end[i] (Layer::Robot), link_color unless hit.
void add_robot(const Robot& robot, const BodySpec& body, const Kinematics& k, const Color& link_color,
               const RobotHits& hits, Scene& out);

// Layer::Joints: a disc at each joint; for a revolute joint with both
// limits an arc over [prev + min, prev + max] (prev: world angle of the
// link the joint sits on, the heading for the root; a0 is not wrapped, so
// a1 - a0 = max - min) and a needle at prev + q; for one limit, a tick at
// it. A prismatic joint's stroke [min, max] is a thin capsule along its
// axis with end ticks. Ranges turn red when the joint is within warn of a
// limit. Then the EE disc (red when hit); for a tree, a hand disc on every
// tip (red when one is hit), a hairline from each tip of the operational
// point to p_e, and p_e as a smaller disc with a light centre.
void add_joints(const Robot& robot, const BodySpec& body, const Kinematics& k, const VecQ& q, double warn, bool ranges,
                const RobotHits& hits, Scene& out);

// Radius of the limit arcs [m], from the link width.
double limit_arc_radius(const BodySpec& body);

// A ghost (Layer::Ghosts): links and the chassis and wheel outlines.
void add_ghost(const Robot& robot, const BodySpec& body, const Kinematics& k, Scene& out);

}  // namespace mm::scene

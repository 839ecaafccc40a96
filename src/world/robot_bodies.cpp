// The robot as kinematic bodies: the platform (chassis and wheels), one
// capsule per link and a disc on every tip (the EE of a serial chain, each
// hand of a tree; the operational point between hands is no body). Kinematic bodies move exactly at
// the velocity they are given, push dynamic props, and ignore walls and
// each other.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "world/world_impl.hpp"

namespace mm {

namespace {

// Below this the box of a capsule stays this long [m]: a degenerate polygon
// would break the collision code, and the caps cover it anyway.
constexpr float kMinHalfLength = 1e-4f;
// A prismatic link is reshaped when its length is off by more than this [m].
constexpr float kResizeTolerance = 1e-6f;

b2Body* kinematic_body(b2World& world) {
  b2BodyDef def;
  def.type = b2_kinematicBody;
  // The robot is driven every step: never sleeping keeps it and whatever it
  // touches simulated, whatever Box2D's sleep heuristics would decide.
  def.allowSleep = false;
  return world.CreateBody(&def);
}

b2Fixture* add_shape(b2Body* body, const b2Shape& shape, Part part, int index) {
  b2FixtureDef def;
  def.shape = &shape;
  def.userData = make_tag(part, index);
  return body->CreateFixture(&def);
}

// Shapes the capsule of a link in place, spanning local x from a to b [m]
// on the body's x axis. Box2D reads the shapes afresh in every collision
// and recomputes the broad-phase boxes after every step, so editing them
// keeps the contacts and their warm starting, unlike a new fixture.
void shape_link(LinkBody& link, float a, float b, float half_width) {
  link.a = a;
  link.b = b;
  const float half = std::max(0.5f * std::abs(b - a), kMinHalfLength);
  static_cast<b2PolygonShape*>(link.box->GetShape())->SetAsBox(half, half_width, b2Vec2(0.5f * (a + b), 0.0f), 0.0f);
  static_cast<b2CircleShape*>(link.cap_a->GetShape())->m_p.Set(a, 0.0f);
  static_cast<b2CircleShape*>(link.cap_b->GetShape())->m_p.Set(b, 0.0f);
}

// The span of link i on its body: a revolute link hangs from its joint
// (origin at points[i]); a prismatic link's rod rides with its far end
// (origin at link_end[i]) and reaches back to the joint, so its length
// changes at the joint end, where the rod slides into its housing.
std::pair<float, float> link_span(const Joint& joint, double q) {
  if (joint.type == JointType::Revolute) return {0.0f, static_cast<float>(joint.length)};
  return {static_cast<float>(-(joint.length + q)), 0.0f};
}

void drive_body(b2Body* body, const BodyPose& target, double h) {
  // Box2D's angle is not wrapped; keeping it within 2 pi keeps its float
  // resolution near 5e-7 rad however often the robot turns.
  if (std::abs(body->GetAngle()) > 2.0f * std::numbers::pi_v<float>) {
    body->SetTransform(body->GetPosition(), static_cast<float>(wrap_angle(body->GetAngle())));
  }
  const b2Vec2 p = body->GetPosition();
  body->SetLinearVelocity(
      b2Vec2(static_cast<float>((target.position.x() - p.x) / h), static_cast<float>((target.position.y() - p.y) / h)));
  body->SetAngularVelocity(static_cast<float>(wrap_angle(target.angle - body->GetAngle()) / h));
}

void place_body(b2Body* body, const BodyPose& target) {
  body->SetTransform(b2Vec2(static_cast<float>(target.position.x()), static_cast<float>(target.position.y())),
                     static_cast<float>(wrap_angle(target.angle)));
  body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body->SetAngularVelocity(0.0f);
}

}  // namespace

RobotBodies build_robot(b2World& world, const Robot& robot, const BodySpec& spec) {
  RobotBodies out;
  out.half_width = static_cast<float>(0.5 * spec.link_width);
  // A little wider than the links, so that the tip is what meets a prop head on.
  out.ee_radius = static_cast<float>(0.75 * spec.link_width);

  // Platform frame: origin p_m, x along the heading R e1, y along R e2.
  out.platform = kinematic_body(world);
  b2PolygonShape chassis;
  chassis.SetAsBox(static_cast<float>(0.5 * spec.chassis_length), static_cast<float>(0.5 * spec.chassis_width));
  add_shape(out.platform, chassis, Part::Chassis, 0);
  for (const double side : {-0.5, 0.5}) {  // wheels on the axle ends, seen from above
    b2PolygonShape wheel;
    wheel.SetAsBox(static_cast<float>(spec.wheel_radius), static_cast<float>(0.5 * spec.wheel_width),
                   b2Vec2(0.0f, static_cast<float>(side * spec.chassis_width)), 0.0f);
    add_shape(out.platform, wheel, Part::Chassis, 0);
  }

  for (int i = 0; i < robot.n; ++i) {
    LinkBody link;
    link.body = kinematic_body(world);
    b2PolygonShape box;
    box.SetAsBox(out.half_width, out.half_width);
    b2CircleShape cap;
    cap.m_radius = out.half_width;
    link.box = add_shape(link.body, box, Part::Link, i);
    link.cap_a = add_shape(link.body, cap, Part::Link, i);
    link.cap_b = add_shape(link.body, cap, Part::Link, i);
    const auto [a, b] = link_span(robot.joints[i], 0.0);
    shape_link(link, a, b, out.half_width);
    out.links.push_back(link);
  }

  for (int i = 0; i < robot.n; ++i) {
    if (!robot.is_tip(i)) continue;
    b2Body* hand = kinematic_body(world);
    b2CircleShape disc;
    disc.m_radius = out.ee_radius;
    add_shape(hand, disc, Part::Ee, static_cast<int>(out.hands.size()));
    out.hands.push_back(hand);
    out.hand_joint.push_back(i);
  }
  return out;
}

RobotTargets robot_targets(const Robot& robot, double theta, const Kinematics& k) {
  RobotTargets t;
  t.platform = {k.p_m, theta};
  int hand = 0;
  for (int i = 0; i < robot.n; ++i) {
    const bool slides = robot.joints[i].type == JointType::Prismatic;
    t.links[i] = {slides ? k.link_end[i] : k.points[i], std::atan2(k.link_dir[i].y(), k.link_dir[i].x())};
    if (robot.is_tip(i)) t.hands[hand++] = {k.link_end[i], 0.0};
  }
  return t;
}

void fit_link_lengths(RobotBodies& bodies, const Robot& robot, const Kinematics& k) {
  for (int i = 0; i < robot.n; ++i) {
    if (robot.joints[i].type != JointType::Prismatic) continue;
    LinkBody& link = bodies.links[i];
    // The model's length, signed along link_dir (negative if it extends backward).
    const double length = (k.link_end[i] - k.points[i]).dot(k.link_dir[i]);
    if (std::abs(static_cast<float>(-length) - link.a) > kResizeTolerance) {
      shape_link(link, static_cast<float>(-length), 0.0f, bodies.half_width);
    }
  }
}

void drive_robot(RobotBodies& bodies, const RobotTargets& t, double h) {
  drive_body(bodies.platform, t.platform, h);
  for (std::size_t i = 0; i < bodies.links.size(); ++i) drive_body(bodies.links[i].body, t.links[i], h);
  for (std::size_t i = 0; i < bodies.hands.size(); ++i) drive_body(bodies.hands[i], t.hands[i], h);
}

void place_robot(RobotBodies& bodies, const RobotTargets& t) {
  place_body(bodies.platform, t.platform);
  for (std::size_t i = 0; i < bodies.links.size(); ++i) place_body(bodies.links[i].body, t.links[i]);
  for (std::size_t i = 0; i < bodies.hands.size(); ++i) place_body(bodies.hands[i], t.hands[i]);
}

void stop_robot(RobotBodies& bodies) {
  bodies.platform->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  bodies.platform->SetAngularVelocity(0.0f);
  for (LinkBody& link : bodies.links) {
    link.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    link.body->SetAngularVelocity(0.0f);
  }
  for (b2Body* hand : bodies.hands) {
    hand->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    hand->SetAngularVelocity(0.0f);
  }
}

}  // namespace mm

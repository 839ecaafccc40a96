#include "world/coop_world.hpp"

#include <stdexcept>
#include <vector>

#include "world/world_impl.hpp"

namespace mm {

namespace {

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

// Box or convex polygon, with density = mass / area; collides with nothing.
void add_object_shape(b2Body* body, const ObjectSpec& spec) {
  b2PolygonShape shape;
  if (spec.shape == ObjectShape::Box) {
    shape.SetAsBox(static_cast<float>(0.5 * spec.size.x()), static_cast<float>(0.5 * spec.size.y()));
  } else {
    std::vector<b2Vec2> points;
    for (const Vec2& v : spec.vertices) points.push_back(b2(v));
    shape.Set(points.data(), static_cast<int32>(points.size()));
  }
  b2MassData unit;
  shape.ComputeMass(&unit, 1.0f);  // unit.mass = the area [m^2]
  b2FixtureDef def;
  def.shape = &shape;
  def.density = static_cast<float>(spec.mass) / unit.mass;
  def.filter.maskBits = 0;  // held, not pushed: no contacts at all
  body->CreateFixture(&def);
}

}  // namespace

struct CoopWorld::Impl {
  explicit Impl(const RunSpec& scenario);
  void place(const Run& sim);

  std::vector<Robot> robots;
  b2World world{b2Vec2(0.0f, 0.0f)};  // top view: no gravity
  std::vector<RobotBodies> bodies;
  b2Body* object = nullptr;
};

CoopWorld::Impl::Impl(const RunSpec& scenario) {
  for (const RobotSpec& r : scenario.robots) {
    robots.push_back(r.robot);
    bodies.push_back(build_robot(world, r.robot, r.body));
    Kinematics k;
    compute_kinematics(r.robot, r.initial, k);
    fit_link_lengths(bodies.back(), r.robot, k);
    place_robot(bodies.back(), robot_targets(r.robot, r.initial.theta, k));
  }
  const Pose2& start = scenario.transport->object_path.poses.front();
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.allowSleep = false;
  def.position = b2(start.p);
  def.angle = static_cast<float>(start.phi);
  def.linearDamping = static_cast<float>(scenario.transport->object.damping);
  def.angularDamping = static_cast<float>(scenario.transport->object.damping);
  object = world.CreateBody(&def);
  add_object_shape(object, scenario.transport->object);
  // Each EE holds the object at its grasp point, free to turn about it.
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    b2RevoluteJointDef joint;
    joint.bodyA = bodies[i].hands.front();
    joint.bodyB = object;
    joint.localAnchorA.SetZero();  // the EE body's origin is p_e
    joint.localAnchorB = b2(scenario.transport->grasps[i]);
    joint.referenceAngle = object->GetAngle() - bodies[i].hands.front()->GetAngle();
    joint.collideConnected = false;
    world.CreateJoint(&joint);
  }
}

void CoopWorld::Impl::place(const Run& sim) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Simulation& r = sim.robot(static_cast<int>(i));
    fit_link_lengths(bodies[i], robots[i], r.kinematics());
    place_robot(bodies[i], robot_targets(robots[i], r.state().theta, r.kinematics()));
  }
  const Pose2 fit = sim.fitted_pose();
  object->SetTransform(b2(fit.p), static_cast<float>(fit.phi));
  object->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  object->SetAngularVelocity(0.0f);
}

CoopWorld::CoopWorld(const RunSpec& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
CoopWorld::~CoopWorld() = default;
CoopWorld::CoopWorld(CoopWorld&&) noexcept = default;
CoopWorld& CoopWorld::operator=(CoopWorld&&) noexcept = default;

void CoopWorld::advance(const Run& sim) {
  const double dt = sim.spec().sim.dt;
  // Box2D integrates over the float dt: aim with exactly that step.
  const double h = static_cast<float>(dt);
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const Simulation& r = sim.robot(static_cast<int>(i));
    fit_link_lengths(impl_->bodies[i], impl_->robots[i], r.kinematics());
    drive_robot(impl_->bodies[i], robot_targets(impl_->robots[i], r.state().theta, r.kinematics()), h);
  }
  impl_->world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
}

void CoopWorld::reset(const Run& sim) { impl_->place(sim); }

namespace {
BodyPose pose_of(const b2Body* body) { return {Vec2(body->GetPosition().x, body->GetPosition().y), body->GetAngle()}; }
}  // namespace

int CoopWorld::num_robots() const { return static_cast<int>(impl_->bodies.size()); }
BodyPose CoopWorld::object_pose() const { return pose_of(impl_->object); }
BodyPose CoopWorld::ee_pose(int robot) const {
  return pose_of(impl_->bodies.at(static_cast<std::size_t>(robot)).hands.front());
}
BodyPose CoopWorld::platform_pose(int robot) const {
  return pose_of(impl_->bodies.at(static_cast<std::size_t>(robot)).platform);
}

}  // namespace mm

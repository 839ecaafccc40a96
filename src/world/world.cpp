// The World's life cycle and the per-step following of the model.
//
// Each step every kinematic body gets the velocity that lands it on the
// model's next pose, v = (p_next - p_body) / dt and
// w = wrap(theta_next - theta_body) / dt, measured from where the body is.
// Box2D moves kinematic bodies exactly at their velocity, so the body lands
// on the target up to float rounding, and that rounding does not build up:
// the next step starts again from the body's actual pose.
#include <stdexcept>

#include "world/world_impl.hpp"

namespace mm {

namespace {

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

}  // namespace

World::Impl::Impl(const RobotSpec& r, const WorldSpec& surroundings) : robot(r.robot), spec(surroundings) {
  world.SetContactListener(&friction);
  b2BodyDef ground_def;
  ground = world.CreateBody(&ground_def);
  bodies = build_robot(world, robot, r.body);
  props = build_props(world, spec.props);
  walls = build_walls(world, spec.walls);
  Kinematics k;
  compute_kinematics(robot, r.initial, k);
  teleport(r.initial.theta, k);
}

void World::Impl::step(double dt) {
  world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
  find_overlaps(bodies, walls, overlaps);
  if (overlaps.any()) ++overlap_steps;
}

void World::Impl::teleport(double theta, const Kinematics& k) {
  fit_link_lengths(bodies, robot, k);
  place_robot(bodies, robot_targets(robot, theta, k));
  find_overlaps(bodies, walls, overlaps);
}

World::World(const RobotSpec& robot, const WorldSpec& surroundings)
    : impl_(std::make_unique<Impl>(robot, surroundings)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::advance(const Simulation& sim) { follow(sim.state().theta, sim.kinematics(), sim.sim_params().dt); }

void World::follow(double theta, const Kinematics& target, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("World::follow: dt must be > 0");
  // Box2D integrates over the float dt: aim with exactly that step.
  const double h = static_cast<float>(dt);
  // New lengths first, so that shape and pose agree at the end of the step.
  fit_link_lengths(impl_->bodies, impl_->robot, target);
  drive_robot(impl_->bodies, robot_targets(impl_->robot, theta, target), h);
  impl_->step(dt);
}

void World::step_only(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("World::step_only: dt must be > 0");
  stop_robot(impl_->bodies);
  impl_->step(dt);
}

void World::reset(const Simulation& sim) {
  release();
  place_props(impl_->props, impl_->spec.props);
  impl_->overlap_steps = 0;
  impl_->teleport(sim.state().theta, sim.kinematics());
}

namespace {

BodyPose pose_of(const b2Body* body) { return {Vec2(body->GetPosition().x, body->GetPosition().y), body->GetAngle()}; }

}  // namespace

int World::num_links() const { return static_cast<int>(impl_->bodies.links.size()); }
BodyPose World::platform_pose() const { return pose_of(impl_->bodies.platform); }
BodyPose World::link_pose(int i) const { return pose_of(impl_->bodies.links.at(static_cast<std::size_t>(i)).body); }
BodyPose World::ee_pose() const { return pose_of(impl_->bodies.hands.front()); }
int World::num_hands() const { return static_cast<int>(impl_->bodies.hands.size()); }
BodyPose World::hand_pose(int h) const { return pose_of(impl_->bodies.hands[static_cast<std::size_t>(h)]); }
int World::hand_joint(int h) const { return impl_->bodies.hand_joint[static_cast<std::size_t>(h)]; }
int World::num_props() const { return static_cast<int>(impl_->props.size()); }
BodyPose World::prop_pose(int i) const { return pose_of(impl_->props.at(static_cast<std::size_t>(i))); }
double World::ee_radius() const { return impl_->bodies.ee_radius; }

double World::link_length(int i) const {
  const LinkBody& link = impl_->bodies.links.at(static_cast<std::size_t>(i));
  return static_cast<double>(link.b) - static_cast<double>(link.a);
}

}  // namespace mm

#include "world/push_task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mm {

std::optional<PushTask> PushTask::from(const WorldSpec& world) {
  const PushSpec& spec = world.push;
  if (!spec.enabled) return std::nullopt;
  return PushTask(spec, world.props.at(static_cast<std::size_t>(spec.prop)));
}

PushTask::PushTask(const PushSpec& spec, const PropSpec& prop) : spec_(spec), prop_(prop) {}

double PushTask::extent(const Vec2& u, double angle) const {
  if (prop_.shape == PropShape::Disc) return prop_.radius;
  // A box's support distance: half-extents projected on u in its frame.
  const Vec2 ex(std::cos(angle), std::sin(angle));
  const Vec2 ey = perp(ex);
  return 0.5 * prop_.size.x() * std::abs(u.dot(ex)) + 0.5 * prop_.size.y() * std::abs(u.dot(ey));
}

double PushTask::distance(const World& world) const {
  return (spec_.goal - world.prop_pose(spec_.prop).position).norm();
}

void PushTask::report(const World& world, RobotSummary& summary) const {
  summary.push_distance = distance(world);
  if (!reached(world)) {
    summary.converged = false;
    summary.t_converged = std::numeric_limits<double>::quiet_NaN();
  }
}

void PushTask::update(Simulation& sim, const World& world) {
  if (!started_) {
    started_ = true;
    target_ = sim.reference().p;  // the scenario's [target]: where the set-point starts
  }
  const BodyPose prop = world.prop_pose(spec_.prop);
  const Vec2 to_goal = spec_.goal - prop.position;
  const double dist = to_goal.norm();
  // Steer toward the goal while it is some way off; nearer, the direction
  // to it turns fast with any sideways slip, so push straight on.
  if (!steered_ || (phase_ != Phase::Done && dist > kSteerRadius)) {
    if (dist > 1e-9) direction_ = to_goal / dist;
    steered_ = true;
  }
  const double ahead = to_goal.dot(direction_);  // still to go along d [m]
  // Done when the centre is close enough, or has drawn level with the goal
  // (it slipped past beside it): pushing on would send it away.
  if (phase_ == Phase::Push && (dist <= 0.5 * spec_.tolerance || ahead <= 0.0)) phase_ = Phase::Done;
  const double reach = extent(direction_, prop.angle) + world.ee_radius();
  const Vec2 behind = prop.position - (reach + kStandoff) * direction_;
  if (phase_ == Phase::Done && !held_) {
    held_ = true;
    hold_ = behind;
  }

  const Vec2& p_e = sim.kinematics().p_e;
  if (phase_ == Phase::Approach && (p_e - behind).norm() < 0.5 * kStandoff) phase_ = Phase::Push;

  Vec2 goal_point = behind;
  if (phase_ == Phase::Push) goal_point = prop.position - (reach - std::clamp(ahead, 0.0, spec_.press)) * direction_;
  if (phase_ == Phase::Done) goal_point = hold_;

  // Rate limit: at most target_speed * dt per step.
  const Vec2 move = goal_point - target_;
  const double max_move = spec_.target_speed * sim.sim_params().dt;
  const double len = move.norm();
  target_ += len > max_move ? Vec2(move * (max_move / len)) : move;
  sim.set_target(target_);
}

}  // namespace mm

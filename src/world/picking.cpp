// Dragging a prop with the mouse, as the Box2D testbed does: a mouse joint
// (a soft spring with a force cap) between a static ground body and the prop.
#include <limits>
#include <stdexcept>

#include "world/world_impl.hpp"

namespace mm {

namespace {

constexpr float kSpringHz = 5.0f;            // spring frequency [Hz]
constexpr float kDampingRatio = 0.7f;        // of the spring
constexpr float kMaxAcceleration = 1000.0f;  // force cap per unit mass [m/s^2]

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

}  // namespace

std::optional<int> World::prop_at(const Vec2& world_point) const {
  const b2Vec2 p = to_b2(world_point);
  std::optional<int> best;
  float best_d2 = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < impl_->props.size(); ++i) {
    const b2Body* body = impl_->props[i];
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (!f->TestPoint(p)) continue;
      const float d2 = (body->GetWorldCenter() - p).LengthSquared();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = static_cast<int>(i);
      }
    }
  }
  return best;
}

void World::grab(int prop, const Vec2& point) {
  if (prop < 0 || prop >= static_cast<int>(impl_->props.size())) throw std::out_of_range("World::grab: no such prop");
  release();
  b2Body* body = impl_->props[static_cast<std::size_t>(prop)];
  b2MouseJointDef def;
  def.bodyA = impl_->ground;
  def.bodyB = body;
  def.target = to_b2(point);  // also the anchor on the prop
  def.maxForce = kMaxAcceleration * body->GetMass();
  b2LinearStiffness(def.stiffness, def.damping, kSpringHz, kDampingRatio, def.bodyA, def.bodyB);
  impl_->mouse = static_cast<b2MouseJoint*>(impl_->world.CreateJoint(&def));
  impl_->grabbed = prop;
  body->SetAwake(true);
}

void World::drag_to(const Vec2& point) {
  if (impl_->mouse != nullptr) impl_->mouse->SetTarget(to_b2(point));
}

void World::release() {
  if (impl_->mouse == nullptr) return;
  impl_->world.DestroyJoint(impl_->mouse);
  impl_->mouse = nullptr;
  impl_->grabbed = -1;
}

}  // namespace mm

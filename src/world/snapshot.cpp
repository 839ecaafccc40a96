#include "world/world_impl.hpp"

namespace mm {

namespace {

bool is_robot(Part part) { return part == Part::Chassis || part == Part::Link || part == Part::Ee; }

}  // namespace

WorldSnapshot World::snapshot() const {
  const Impl& w = *impl_;
  WorldSnapshot s;
  for (std::size_t i = 0; i < w.props.size(); ++i) {
    const PropSpec& spec = w.spec.props[i];
    const b2Body* body = w.props[i];
    PropPose p;
    p.shape = spec.shape;
    p.size = spec.size;
    p.radius = spec.radius;
    p.position = Vec2(body->GetPosition().x, body->GetPosition().y);
    p.angle = body->GetAngle();
    p.grabbed = w.grabbed == static_cast<int>(i);
    s.props.push_back(p);
  }
  // Touching as of the last step's collision pass (Box2D keeps a contact
  // while the bounding boxes overlap, touching or not).
  for (const b2Contact* c = w.world.GetContactList(); c != nullptr; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const PartTag a = tag_of(c->GetFixtureA()), b = tag_of(c->GetFixtureB());
    if (a.part == Part::Prop && is_robot(b.part)) s.props[static_cast<std::size_t>(a.index)].touching_robot = true;
    if (b.part == Part::Prop && is_robot(a.part)) s.props[static_cast<std::size_t>(b.index)].touching_robot = true;
  }
  s.walls = w.spec.walls;
  s.wall_hit = w.overlaps.wall_hit;
  s.chassis_hit = w.overlaps.chassis_hit;
  s.link_hit = w.overlaps.link_hit;
  s.ee_hit = w.overlaps.ee_hit;
  s.overlap_steps = w.overlap_steps;
  s.has_grab = w.mouse != nullptr;
  if (s.has_grab) s.grab_target = Vec2(w.mouse->GetTarget().x, w.mouse->GetTarget().y);
  return s;
}

}  // namespace mm

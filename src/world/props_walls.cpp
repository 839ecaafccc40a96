// Props: dynamic bodies the robot pushes. Walls: static obstacles. One body
// each, so that a fixture's tag names its prop or wall.
#include "world/world_impl.hpp"

namespace mm {

namespace {

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

}  // namespace

std::vector<b2Body*> build_props(b2World& world, const std::vector<PropSpec>& specs) {
  std::vector<b2Body*> props;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const PropSpec& p = specs[i];
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(p.position);
    def.angle = static_cast<float>(p.angle);
    // Seen from above there is no floor contact: its drag is a damping [1/s].
    def.linearDamping = static_cast<float>(p.damping);
    def.angularDamping = static_cast<float>(p.damping);
    b2Body* body = world.CreateBody(&def);

    b2PolygonShape box;
    b2CircleShape disc;
    b2FixtureDef fixture;
    if (p.shape == PropShape::Box) {
      box.SetAsBox(static_cast<float>(0.5 * p.size.x()), static_cast<float>(0.5 * p.size.y()));
      fixture.shape = &box;
    } else {
      disc.m_radius = static_cast<float>(p.radius);
      fixture.shape = &disc;
    }
    fixture.density = static_cast<float>(p.density);
    fixture.friction = static_cast<float>(p.friction);
    fixture.userData = make_tag(Part::Prop, static_cast<int>(i));
    body->CreateFixture(&fixture);
    props.push_back(body);
  }
  return props;
}

void place_props(const std::vector<b2Body*>& props, const std::vector<PropSpec>& specs) {
  for (std::size_t i = 0; i < props.size(); ++i) {
    props[i]->SetTransform(to_b2(specs[i].position), static_cast<float>(specs[i].angle));
    props[i]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    props[i]->SetAngularVelocity(0.0f);
    props[i]->SetAwake(true);
  }
}

std::vector<b2Body*> build_walls(b2World& world, const std::vector<WallSpec>& specs) {
  std::vector<b2Body*> walls;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const WallSpec& w = specs[i];
    b2BodyDef def;  // static, at the world origin: the shapes carry the geometry
    b2Body* body = world.CreateBody(&def);
    b2EdgeShape segment;
    b2PolygonShape box;
    b2FixtureDef fixture;
    if (w.shape == WallShape::Segment) {
      segment.SetTwoSided(to_b2(w.from), to_b2(w.to));
      fixture.shape = &segment;
    } else {
      box.SetAsBox(static_cast<float>(0.5 * w.size.x()), static_cast<float>(0.5 * w.size.y()), to_b2(w.position),
                   static_cast<float>(w.angle));
      fixture.shape = &box;
    }
    fixture.userData = make_tag(Part::Wall, static_cast<int>(i));
    body->CreateFixture(&fixture);
    walls.push_back(body);
  }
  return walls;
}

}  // namespace mm

#include "world/world_impl.hpp"

namespace mm {

// Box2D mixes two frictions as sqrt(fa fb) when a contact starts; a prop's
// coefficient is meant against the robot and the walls, whose fixtures
// have none of their own, so it replaces the mix there.
void PropFriction::PreSolve(b2Contact* contact, const b2Manifold* /*old_manifold*/) {
  const b2Fixture* a = contact->GetFixtureA();
  const b2Fixture* b = contact->GetFixtureB();
  const bool a_prop = tag_of(a).part == Part::Prop;
  const bool b_prop = tag_of(b).part == Part::Prop;
  if (a_prop && !b_prop) contact->SetFriction(a->GetFriction());
  if (b_prop && !a_prop) contact->SetFriction(b->GetFriction());
}

}  // namespace mm

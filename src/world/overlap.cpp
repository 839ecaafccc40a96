// Robot-wall overlaps. Box2D makes no contacts between kinematic and static
// bodies, so every robot fixture is tested against every wall fixture whose
// bounding box it meets (there are few walls).
#include <algorithm>

#include <box2d/b2_distance.h>

#include "world/world_impl.hpp"

namespace mm {

namespace {

// The true rounding radius of a shape [m]: a circle's radius. Box2D also
// gives polygons and edges a 1 cm skin (b2_polygonRadius) that b2TestOverlap
// counts, which would flag a wall 2 cm away; the distance is taken between
// the cores here and compared with the real radii instead.
float true_radius(const b2Shape* shape) { return shape->GetType() == b2Shape::e_circle ? shape->m_radius : 0.0f; }

b2AABB box_of(const b2Fixture* fixture) {
  b2AABB box;
  fixture->GetShape()->ComputeAABB(&box, fixture->GetBody()->GetTransform(), 0);
  return box;
}

bool touches(const b2Fixture* a, const b2Fixture* b) {
  b2DistanceInput input;
  input.proxyA.Set(a->GetShape(), 0);
  input.proxyB.Set(b->GetShape(), 0);
  input.transformA = a->GetBody()->GetTransform();
  input.transformB = b->GetBody()->GetTransform();
  input.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  // Interpenetrating cores give 0; the margin is b2TestOverlap's.
  return output.distance < true_radius(a->GetShape()) + true_radius(b->GetShape()) + 10.0f * b2_epsilon;
}

// Tests every fixture of one robot body; returns whether any overlaps.
bool test_body(const b2Body* body, const std::vector<b2Body*>& walls, Overlaps& out) {
  bool hit = false;
  for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    const b2AABB box = box_of(f);
    for (std::size_t w = 0; w < walls.size(); ++w) {
      for (const b2Fixture* g = walls[w]->GetFixtureList(); g != nullptr; g = g->GetNext()) {
        if (!b2TestOverlap(box, box_of(g)) || !touches(f, g)) continue;
        out.wall_hit[w] = true;
        hit = true;
      }
    }
  }
  return hit;
}

}  // namespace

bool Overlaps::any() const {
  return chassis_hit || ee_hit || std::find(link_hit.begin(), link_hit.end(), true) != link_hit.end();
}

void find_overlaps(const RobotBodies& robot, const std::vector<b2Body*>& walls, Overlaps& out) {
  out.wall_hit.assign(walls.size(), false);
  out.link_hit.assign(robot.links.size(), false);
  out.chassis_hit = test_body(robot.platform, walls, out);
  for (std::size_t i = 0; i < robot.links.size(); ++i) out.link_hit[i] = test_body(robot.links[i].body, walls, out);
  out.ee_hit = false;
  for (b2Body* hand : robot.hands) out.ee_hit = test_body(hand, walls, out) || out.ee_hit;
}

}  // namespace mm

// The dual arm in the Box2D world: a hand disc on each tip and none on the
// operational point between them, links riding on their parents' ends, all
// tracking the model over a whole run.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scenario_loader.hpp"
#include "world/world.hpp"

namespace mm {
namespace {

TEST(TreeWorld, HandsAndLinksFollowTheDualArm) {
  const Scenario sc = load_scenario_arg("dual_arm");
  Simulation sim(sc);
  World world(sc);
  ASSERT_EQ(world.num_links(), 5);
  ASSERT_EQ(world.num_hands(), 2);
  EXPECT_EQ(world.hand_joint(0), 2);
  EXPECT_EQ(world.hand_joint(1), 4);
  double worst = 0.0, worst_angle = 0.0, gap = 1e9;
  auto compare = [&] {
    const Kinematics& k = sim.kinematics();
    for (int h = 0; h < 2; ++h) {
      worst = std::max(worst, (world.hand_pose(h).position - k.link_end[world.hand_joint(h)]).norm());
      gap = std::min(gap, (world.hand_pose(h).position - k.p_e).norm());
    }
    for (int i = 0; i < 5; ++i) {
      worst = std::max(worst, (world.link_pose(i).position - k.points[i]).norm());
      worst_angle =
          std::max(worst_angle,
                   std::abs(wrap_angle(world.link_pose(i).angle - std::atan2(k.link_dir[i].y(), k.link_dir[i].x()))));
    }
  };
  compare();
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long s = 0; s < steps; ++s) {
    sim.step();
    world.advance(sim);
    compare();
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_angle, 1e-4);
  // The hands are apart, so no body sits on the midpoint between them.
  EXPECT_GT(gap, 0.2);
}

}  // namespace
}  // namespace mm

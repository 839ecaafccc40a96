// The carried object in the Box2D world: a dynamic body held only by
// revolute joints at the EEs. It must end up where the EEs put it (the
// model's EE-fitted pose) at every step, and so at the end of its path.
#include "world/coop_world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/run_loader.hpp"

namespace mm {
namespace {

class CoopWorldFollows : public ::testing::TestWithParam<const char*> {};

TEST_P(CoopWorldFollows, ObjectBodyRidesOnTheGrasp) {
  const RunSpec scenario = load_run_arg(GetParam());
  mm::Run sim(scenario);
  CoopWorld world(scenario);
  ASSERT_EQ(world.num_robots(), sim.num_robots());
  double max_dp = 0.0, max_dphi = 0.0;
  const long steps = std::lround(scenario.sim.duration / scenario.sim.dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    world.advance(sim);
    const Pose2 fit = sim.fitted_pose();
    const BodyPose body = world.object_pose();
    max_dp = std::max(max_dp, (body.position - fit.p).norm());
    max_dphi = std::max(max_dphi, std::abs(wrap_angle(body.angle - fit.phi)));
  }
  EXPECT_LE(max_dp, 1e-3);
  EXPECT_LE(max_dphi, 1e-3);
  const Pose2& end = scenario.transport->object_path.poses.back();
  EXPECT_LE((world.object_pose().position - end.p).norm(), 2e-3);
  for (int i = 0; i < sim.num_robots(); ++i) {
    EXPECT_LE((world.ee_pose(i).position - sim.robot(i).kinematics().p_e).norm(), 1e-5) << "robot " << i;
  }
  std::cout << GetParam() << ": object body within " << max_dp << " m and " << max_dphi << " rad of the fitted pose\n";
}

INSTANTIATE_TEST_SUITE_P(Assets, CoopWorldFollows, ::testing::Values("coop_bar", "coop_triangle"));

TEST(CoopWorld, ResetPutsTheObjectBack) {
  const RunSpec scenario = load_run_arg("coop_bar");
  mm::Run sim(scenario);
  CoopWorld world(scenario);
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    world.advance(sim);
  }
  sim.reset();
  world.reset(sim);
  EXPECT_LE((world.object_pose().position - scenario.transport->object_path.poses.front().p).norm(), 1e-5);
}

}  // namespace
}  // namespace mm

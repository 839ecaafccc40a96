// Cost of one cooperative step against the number of robots.
//
//   BM_CoopStep/N   N = 1 .. 6 copies of coop_triangle's robot, placed
//                   evenly around the triangle (grasp 0.6 m from its centre,
//                   each platform facing it), carrying it along
//                   coop_triangle's object path
//   BM_CoopStep_triangle, BM_CoopStep_bar   the shipped scenarios
//
// As in step_bench, each run is stepped through its whole mode sequence and
// reset() inside the timed loop after sim.duration (once in 40000 steps).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/io/run_loader.hpp"
#include "core/sim/run.hpp"
#include "core/model/kinematics.hpp"

namespace {

constexpr double kGraspRadius = 0.6;  // [m] from the object's centre

// N robots like coop_triangle's robot 0, robot k at the angle 2 pi k / N.
mm::RunSpec replicated(int n) {
  const mm::RunSpec base = mm::load_run_arg("coop_triangle");
  mm::RunSpec c = base;
  c.robots.clear();
  c.references.clear();
  c.transport->grasps.clear();
  const mm::RobotSpec& model = base.robots.front();
  // The EE in the platform frame at q0 (platform at the origin, heading 0).
  mm::State home = model.initial;
  home.x = home.y = home.theta = 0.0;
  mm::Kinematics k;
  mm::compute_kinematics(model.robot, home, k);
  const mm::Pose2& start = base.transport->object_path.poses.front();
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n + 0.5 * std::numbers::pi;
    mm::RobotSpec r = model;
    const mm::Vec2 g = kGraspRadius * mm::Vec2(std::cos(a), std::sin(a));
    const double theta = a + std::numbers::pi;
    const mm::Vec2 ee_offset(std::cos(theta) * k.p_e.x() - std::sin(theta) * k.p_e.y(),
                             std::sin(theta) * k.p_e.x() + std::cos(theta) * k.p_e.y());
    const mm::Vec2 grasp = mm::object_point(start, g);
    r.initial.theta = theta;
    r.initial.x = grasp.x() - ee_offset.x();
    r.initial.y = grasp.y() - ee_offset.y();
    c.robots.push_back(r);
    c.references.push_back(base.references.front());  // only its speed, the object path's, is read
    c.transport->grasps.push_back(g);
  }
  return c;
}

void step_loop(benchmark::State& state, const mm::RunSpec& scenario) {
  mm::Run sim(scenario);
  const long reset_every = std::lround(40.0 / scenario.sim.dt);
  for (auto _ : state) {
    sim.step();
    if (sim.step_count() >= reset_every) sim.reset();
    benchmark::DoNotOptimize(sim.path_s());
  }
  state.counters["robots"] = sim.num_robots();
}

void BM_CoopStep(benchmark::State& state) { step_loop(state, replicated(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_CoopStep)->DenseRange(1, 6);

void BM_CoopStep_triangle(benchmark::State& state) { step_loop(state, mm::load_run_arg("coop_triangle")); }
BENCHMARK(BM_CoopStep_triangle);

void BM_CoopStep_bar(benchmark::State& state) { step_loop(state, mm::load_run_arg("coop_bar")); }
BENCHMARK(BM_CoopStep_bar);

}  // namespace

BENCHMARK_MAIN();

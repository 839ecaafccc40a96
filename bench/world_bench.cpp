// Cost of one full step with the Box2D world: the simulation step, then the
// world following it (the robot's kinematic bodies driven onto the model's
// pose, b2World::Step, the wall-overlap test), as `mmsim-headless render`
// and the window do every sim step.
//
//   BM_StepWithWorld/paper_3r     the paper robot: platform, 3 links and the
//                                 EE disc, 5 kinematic bodies, no props or walls
//   BM_StepWithWorld/props_walls  the same robot with 2 props and 2 walls
//   BM_B2WorldStep/0              b2World::Step of an empty world: Box2D's
//                                 fixed cost per step
//   BM_B2WorldStep/5              b2World::Step with 5 kinematic bodies
//                                 moving, no contacts: Box2D's share of the
//                                 paper robot's world step
//
// As in step_bench, each sim runs through its whole mode sequence and
// starts over after sim.duration (the reset is amortised over 20000 steps).
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "world/world.hpp"

namespace {

// As in src/world/world.cpp.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

void BM_StepWithWorld(benchmark::State& state, const char* scenario_name) {
  mm::Scenario scenario;
  try {
    scenario = mm::load_scenario_arg(scenario_name);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  mm::Simulation sim(scenario);
  mm::World world(scenario);
  const long cycle = std::max(1L, std::lround(scenario.sim.duration / scenario.sim.dt));
  long k = 0;
  for (auto _ : state) {
    sim.step();
    world.advance(sim);
    benchmark::DoNotOptimize(sim.state());
    if (++k == cycle) {
      sim.reset();
      world.reset(sim);
      k = 0;
    }
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// range(0) kinematic capsules 0.7 m long, spread out so that they never
// touch, each turning and drifting slowly as the robot's bodies do.
void BM_B2WorldStep(benchmark::State& state) {
  b2World world(b2Vec2(0.0f, 0.0f));
  std::vector<b2Body*> bodies;
  for (int i = 0; i < state.range(0); ++i) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position.Set(3.0f * static_cast<float>(i), 0.0f);
    b2Body* body = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(0.35f, 0.03f);
    body->CreateFixture(&box, 1.0f);
    body->SetLinearVelocity(b2Vec2(0.1f, 0.05f));
    body->SetAngularVelocity(0.3f);
    bodies.push_back(body);
  }
  long k = 0;
  for (auto _ : state) {
    world.Step(0.001f, kVelocityIterations, kPositionIterations);
    if (++k == 20000) {  // back to the start, as the robot's cycle does
      for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
        bodies[static_cast<size_t>(i)]->SetTransform(b2Vec2(3.0f * static_cast<float>(i), 0.0f), 0.0f);
      }
      k = 0;
    }
    benchmark::ClobberMemory();
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_StepWithWorld, paper_3r, "paper_3r");
BENCHMARK_CAPTURE(BM_StepWithWorld, props_walls, "props_walls");
BENCHMARK(BM_B2WorldStep)->Arg(0)->Arg(5);

}  // namespace

BENCHMARK_MAIN();

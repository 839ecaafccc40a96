// Cost of one simulation step (controller + kinematics + integration) and
// of the kinematics alone.
//
//   BM_Step/paper_3r, BM_Step/prismatic_4  the shipped scenarios
//   BM_Step/dual_arm                       a shipped tree (5 joints, two tips)
//   BM_RunStep/paper_3r                    the same step through the N = 1 Run
//   BM_StepMonitored/paper_3r              a step plus the run monitor's checks
//   BM_Step_joints/N                       a generated N-joint revolute arm
//   BM_Kinematics/3                        compute_kinematics for the 3R robot
//   BM_Kinematics_joints/N                 compute_kinematics for the generated
//                                          N-joint arm, N = 1 .. 8 (from scratch)
//
// A step's cost depends on the mode it runs in, so each sim is stepped
// through its whole mode sequence: after sim.duration of simulated time it
// is reset() and starts over. The reset stays inside the timed loop, since
// Pause/ResumeTiming would cost more than it removes; it runs once per
// duration / dt steps (1 in 20000 for the paper scenario) and costs about
// two steps, so its share of the figures is ~1e-4.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/model/kinematics.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/sim/run.hpp"
#include "core/sim/simulation.hpp"

namespace {

// Total length of the generated arm [m], shared equally by its links so
// that the reach is the same for every joint count.
constexpr double kArmReach = 1.4;

// Serial arm of n revolute joints: joint 1 unconstrained, the others within
// +-2 rad, every joint bent by `bend` at q0 = q*. The target lies beyond the
// reach, so the platform has to move and the run goes through m (and p).
std::string generated_arm_toml(int n, double bend) {
  std::ostringstream t;
  t.precision(17);
  t << "name = \"generated " << n << "R arm\"\n"
    << "[platform]\nx = 0.0\ny = 0.0\ntheta = 0.0\n";
  for (int i = 0; i < n; ++i) {
    t << "[[joints]]\ntype = \"revolute\"\nlength = " << kArmReach / n << "\n";
    if (i > 0) t << "min = -2.0\nmax = 2.0\n";
    t << "q0 = " << bend << "\nq_star = " << bend << "\n";
  }
  t << "[target]\nx = 2.0\ny = 2.0\n"
    << "[sim]\nduration = 20.0\n";
  return t.str();
}

struct GeneratedArm {
  mm::Scenario scenario;
  double bend = 0.0;
};

// The smallest bend from the list that passes the loader's checks. 0.6 rad
// suits most joint counts; a 2R arm that short is too close to its
// straight-arm singularity there (||J^+(q*)|| = 5.4 >= rho' = 4), so it takes
// a larger bend. A 1R arm passes none: its 2 x 1 Jacobian has rank 1, so
// ||J^+|| is infinite at every q*. Throws the last loader error.
GeneratedArm load_generated_arm(int n) {
  constexpr double kBends[] = {0.6, 0.8, 1.0, 1.2};
  for (std::size_t i = 0;; ++i) {
    try {
      const std::string name = "<generated " + std::to_string(n) + "R arm>";
      return {mm::load_scenario_text(generated_arm_toml(n, kBends[i]), name), kBends[i]};
    } catch (const std::exception&) {
      if (i + 1 == std::size(kBends)) throw;
    }
  }
}

std::string bend_label(double bend) {
  std::ostringstream o;
  o << "q*_i=" << bend << "rad";
  return o.str();
}

// Sim: mm::Simulation, or mm::Run (the N = 1 run every front end steps).
template <class Sim>
void step_loop(benchmark::State& state, const mm::Scenario& scenario) {
  Sim sim(scenario);
  const long cycle = std::max(1L, std::lround(scenario.sim.duration / scenario.sim.dt));
  long k = 0;
  for (auto _ : state) {
    sim.step();
    if constexpr (std::is_same_v<Sim, mm::Run>) {
      benchmark::DoNotOptimize(sim.robot(0).state());
    } else {
      benchmark::DoNotOptimize(sim.state());
    }
    if (++k == cycle) {  // amortised, see the top of the file
      sim.reset();
      k = 0;
    }
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Loads a shipped scenario; false (and the benchmark skipped) if it fails.
bool load_or_skip(benchmark::State& state, const char* scenario_name, mm::Scenario& scenario) {
  try {
    scenario = mm::load_scenario_arg(scenario_name);
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

void BM_Step(benchmark::State& state, const char* scenario_name) {
  mm::Scenario scenario;
  if (load_or_skip(state, scenario_name, scenario)) step_loop<mm::Simulation>(state, scenario);
}

// The same step through the N = 1 run (sim/run.hpp), as run, render and
// the window step it: its cost over BM_Step's is the price of one loop for
// N robots.
void BM_RunStep(benchmark::State& state, const char* scenario_name) {
  mm::Scenario scenario;
  if (load_or_skip(state, scenario_name, scenario)) step_loop<mm::Run>(state, scenario);
}

// A step plus the run monitor's guarantee checks (robot_monitor.hpp), as
// `run` and `sweep` do every step: the price of keeping the checks on.
void BM_StepMonitored(benchmark::State& state, const char* scenario_name) {
  mm::Scenario scenario;
  if (!load_or_skip(state, scenario_name, scenario)) return;
  mm::Simulation sim(scenario);
  mm::RobotMonitor monitor;
  const long cycle = std::max(1L, std::lround(scenario.sim.duration / scenario.sim.dt));
  long k = 0;
  for (auto _ : state) {
    sim.step();
    monitor.observe(sim);
    benchmark::DoNotOptimize(monitor.summary());
    if (++k == cycle) {
      sim.reset();
      monitor = mm::RobotMonitor();
      k = 0;
    }
  }
}

void BM_Step_joints(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  GeneratedArm arm;
  try {
    arm = load_generated_arm(n);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.SetLabel(bend_label(arm.bend));
  step_loop<mm::Simulation>(state, arm.scenario);
}

// range(0) = 3: the paper's 3R robot at its initial state.
void BM_Kinematics(benchmark::State& state) {
  mm::Scenario scenario;
  try {
    scenario = mm::load_scenario_arg("paper_3r");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  if (scenario.robot.n != state.range(0)) {
    state.SkipWithError("the paper robot does not have range(0) joints");
    return;
  }
  mm::State s = scenario.initial;
  mm::Kinematics kin;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    mm::compute_kinematics(scenario.robot, s, kin);
    benchmark::DoNotOptimize(kin);
  }
  state.counters["calls/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The generated arm's model without the loader, which refuses N = 1 (see
// load_generated_arm): the kinematics are defined for every N.
void BM_Kinematics_joints(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  mm::Robot robot;
  robot.n = n;
  for (int i = 0; i < n; ++i) {
    mm::Joint& j = robot.joints[static_cast<size_t>(i)];
    j.length = kArmReach / n;
    if (i > 0) {
      j.min = -2.0;
      j.max = 2.0;
    }
  }
  mm::State s;
  s.q = mm::VecQ::Constant(n, 0.6);
  mm::Kinematics kin;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    mm::compute_kinematics(robot, s, kin);
    benchmark::DoNotOptimize(kin);
  }
  state.counters["calls/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Step, paper_3r, "paper_3r");
BENCHMARK_CAPTURE(BM_RunStep, paper_3r, "paper_3r");
BENCHMARK_CAPTURE(BM_StepMonitored, paper_3r, "paper_3r");
BENCHMARK_CAPTURE(BM_Step, prismatic_4, "prismatic_4");
// A tree: the torso and two arms of Fig. 2, the midpoint of the hands as EE.
BENCHMARK_CAPTURE(BM_Step, dual_arm, "dual_arm");
// From 2 joints: with one, J J^T has rank 1, ||J^+|| is infinite and no q*
// passes ||J^+(q*)|| < rho', so such a robot never reaches mode e.
BENCHMARK(BM_Step_joints)->DenseRange(2, mm::kMaxJoints);
BENCHMARK(BM_Kinematics)->Arg(3);
BENCHMARK(BM_Kinematics_joints)->DenseRange(1, mm::kMaxJoints);

}  // namespace

BENCHMARK_MAIN();

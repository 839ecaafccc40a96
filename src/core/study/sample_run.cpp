#include "core/study/sample_run.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include "core/sim/stepper.hpp"

namespace mm::study {

std::vector<RobotDraw> robot_draws(const RunSpec& run) {
  std::vector<RobotDraw> draws;
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const RobotSpec& s = run.robots[i];
    RobotDraw d;
    d.n = s.robot.n;
    d.q0 = s.initial.q;
    d.theta0 = s.initial.theta;
    d.platform = Vec2(s.initial.x, s.initial.y);
    d.target = run.references[i].target;
    draws.push_back(d);
  }
  return draws;
}

SampleResult run_sample(const SampleSetup& setup, std::optional<double> duration, bool early_stop,
                        const std::function<void(Simulation&)>& drive) {
  SampleResult r;
  r.index = setup.index;
  r.sample = setup.sample;
  r.compare_value = setup.compare_value;
  r.vary_values = setup.vary_values;
  if (!setup.run) {
    r.rejected = true;
    r.reason = setup.reason;
    return r;
  }
  const RunSpec& spec = *setup.run;
  r.robots = robot_draws(spec);

  const auto wall0 = std::chrono::steady_clock::now();
  Stepper stepper(spec, nullptr, early_stop);
  if (drive) {
    drive(stepper.run().robot(0));
    stepper.reset();  // t = 0 again, the first mode chosen with the law
  }
  const double run_s = duration.value_or(spec.sim.duration);
  const long steps = std::lround(run_s / spec.sim.dt);
  // finite() every 256 steps: NaN spreads, so it is still caught, at a
  // fraction of the cost of a check per step.
  for (long k = 1; k <= steps && r.finite; ++k) {
    stepper.step();
    // Settled: the steps left would repeat this one exactly, so the monitor
    // could not change (docs/headless.md, "Early stop").
    const bool stop = stepper.settled();
    if ((k & 255) == 0 || k == steps || stop) r.finite = stepper.finite();
    if (stop) break;
  }
  r.summary = stepper.summary();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace mm::study

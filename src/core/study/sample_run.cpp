#include "core/study/sample_run.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include "core/sim/interval_budget.hpp"

namespace mm::study {

void flag_violations(const Scenario&, SampleResult& r) {
  const auto broken = [&](Guarantee g) { return r.summary.broken[static_cast<int>(g)].steps > 0; };
  r.viol_rho = broken(Guarantee::Rho);
  r.viol_eps_e = broken(Guarantee::EpsE);
  r.viol_ee_hold = broken(Guarantee::EeHold);
}

SampleResult run_sample(const SampleSetup& setup, std::optional<double> duration) {
  SampleResult r;
  r.index = setup.index;
  r.vary_values = setup.vary_values;
  if (!setup.scenario) {
    r.rejected = true;
    r.reason = setup.reason;
    return r;
  }
  const Scenario& s = *setup.scenario;
  r.n = s.robot.n;
  r.q0 = s.initial.q;
  r.theta0 = s.initial.theta;
  r.target = s.path.target;

  const auto wall0 = std::chrono::steady_clock::now();
  Simulation sim(s);
  RobotMonitor monitor;
  monitor.observe(sim);
  const double run_s = duration.value_or(s.sim.duration);
  const long steps = std::lround(run_s / s.sim.dt);
  // The chattering rule (sim/interval_budget.hpp) on the sample's own run:
  // the loader's dry run would have refused it, so the sweep rejects it.
  IntervalCounter chatter(sim.mode().mode, run_s, s.sim.dt);
  // finite() every 256 steps: NaN spreads, so it is still caught, at a
  // fraction of the cost of a check per step.
  for (long k = 1; k <= steps && r.finite; ++k) {
    sim.step();
    monitor.observe(sim);
    chatter.observe(k, sim.mode().mode);
    if ((k & 255) == 0 || k == steps) r.finite = sim.finite();
  }
  r.summary = monitor.summary();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  flag_violations(s, r);
  if (s.world.push.enabled || !chatter.count().over()) return r;
  r.rejected = true;
  r.reason = chatter_message(chatter.count());
  return r;
}

}  // namespace mm::study

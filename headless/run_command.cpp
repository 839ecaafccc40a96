// mmsim-headless run [SCENARIO] [--set KEY=VALUE]... [--duration S]
//                    [--trace FILE.csv] [--trace-every N] [--summary text|json|csv]
//                    [--sample I [--seed S] [--vary KEY=LO:HI]... [--margin M] [--target-radius R]]
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_args.hpp"
#include "commands.hpp"
#include "core/coop/coop_loader.hpp"
#include "headless/coop_commands.hpp"
#include "core/scenario/input_error.hpp"
#include "core/sim/run_monitor.hpp"
#include "core/sim/summary_format.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/atomic_file.hpp"
#include "sample_replay.hpp"
#include "world/push_task.hpp"
#include "world/world.hpp"

namespace mm::cli {

int run_command(const std::vector<std::string>& argv) {
  std::vector<std::string> options = {"duration", "trace", "trace-every", "summary", "sample",
                                      "samples"};
  options.insert(options.end(), sample_options().begin(), sample_options().end());
  const Args a = parse_args(argv, options, {});
  // --sample I: sample I of the sweep with the same arguments.
  const std::optional<SampleReplay> replay = sample_replay(a);
  if (!replay) {
    if (auto coop = load_coop_arg(a.scenario, a.sets)) return run_coop(a, *coop);
  }
  const Scenario scenario = replay ? replay->scenario : load_scenario_arg(a.scenario, a.sets);
  show_warnings(scenario.warnings, a.has("strict"), "mmsim-headless");
  const double duration = a.get_positive("duration", scenario.sim.duration);
  if (duration / scenario.sim.dt > 1e10) {
    throw InputError("--duration", "option '--duration " + a.get("duration", "") +
                                       "': more than 1e10 steps of sim.dt");
  }
  const long every = a.get_count("trace-every", 1);
  const std::string format = a.get("summary", "text");
  if (format != "text" && format != "json" && !(format == "csv" && replay)) {
    throw InputError("--summary", "option '--summary " + format +
                                      "': expected text or json (or csv, with --sample)");
  }

  // Open the output before the run, so an unwritable path fails at once.
  std::unique_ptr<AtomicFile> trace_file;
  std::optional<TraceWriter> trace;
  if (a.has("trace")) {
    trace_file = std::make_unique<AtomicFile>(a.get("trace", ""));
    trace.emplace(trace_file->stream(), scenario.robot.n);
    trace->write_header();
  }

  const auto wall0 = std::chrono::steady_clock::now();
  Simulation sim(scenario);
  // The Box2D world only matters when there is something to touch; it
  // changes the run only through a [push] task, and counts robot-wall
  // overlaps for the summary.
  std::optional<World> world;
  if (!scenario.world.props.empty() || !scenario.world.walls.empty()) world.emplace(scenario);
  // [push] moves the target from the prop's pose (it has a prop, so a world).
  std::optional<PushTask> push = PushTask::from(scenario);
  RunMonitor monitor;
  monitor.observe(sim);
  if (trace) trace->write_row(sim);
  const long steps = std::lround(duration / scenario.sim.dt);
  for (long k = 1; k <= steps; ++k) {
    sim.step();
    if (world) world->advance(sim);
    if (push) push->update(sim, *world);
    monitor.observe(sim);
    if (trace && (k % every == 0 || k == steps)) trace->write_row(sim);
    if (!sim.finite()) {
      std::cerr << "mmsim-headless: internal error: the state became non-finite at t = "
                << sim.time() << " s; no trace was written\n";
      return 1;
    }
  }
  if (trace_file) trace_file->commit();

  RunSummary summary = monitor.summary();
  if (world) summary.wall_overlap_steps = world->snapshot().overlap_steps;
  if (push) push->report(*world, summary);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (format == "csv") {
    std::cout << sample_csv(*replay, summary);
  } else if (format == "json") {
    std::cout << summary_json(summary) << "\n";
  } else {
    std::cout << "scenario         " << scenario.name << " (" << scenario.source << ")\n";
    if (replay) std::cout << sample_text(*replay);
    std::cout << summary_text(summary);
  }
  std::cout.flush();
  if (!std::cout) throw IoError("writing the summary to standard output failed");
  // A broken guarantee is its own outcome, whatever the convergence.
  return summary.guarantees_kept() ? 0 : kExitGuaranteeBroken;
}

}  // namespace mm::cli

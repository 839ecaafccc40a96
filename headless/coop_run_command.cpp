// mmsim-headless run on a cooperative scenario: the options of run, a trace
// with one column block per robot (coop_trace_writer.hpp) and a summary with
// the cooperative results and each robot's.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "core/coop/coop_monitor.hpp"
#include "core/coop/coop_summary_format.hpp"
#include "core/coop/coop_trace_writer.hpp"
#include "core/scenario/input_error.hpp"
#include "core/util/atomic_file.hpp"
#include "headless/coop_commands.hpp"

namespace mm::cli {

int run_coop(const Args& a, const CoopScenario& scenario) {
  for (const CoopRobot& r : scenario.robots) show_warnings(r.scenario.warnings, a.has("strict"), "mmsim-headless");
  const double duration = a.get_positive("duration", scenario.sim.duration);
  if (duration / scenario.sim.dt > 1e10) {
    throw InputError("--duration",
                     "option '--duration " + a.get("duration", "") + "': more than 1e10 steps of sim.dt");
  }
  const long every = a.get_count("trace-every", 1);
  const std::string format = a.get("summary", "text");
  if (format != "text" && format != "json") {
    throw InputError("--summary", "option '--summary " + format + "': expected text or json");
  }

  // Open the output before the run, so an unwritable path fails at once.
  std::unique_ptr<AtomicFile> trace_file;
  std::optional<CoopTraceWriter> trace;
  if (a.has("trace")) {
    trace_file = std::make_unique<AtomicFile>(a.get("trace", ""));
    trace.emplace(trace_file->stream(), scenario);
    trace->write_header();
  }

  const auto wall0 = std::chrono::steady_clock::now();
  CoopSimulation sim(scenario);
  CoopMonitor monitor(sim);
  monitor.observe(sim);
  if (trace) trace->write_row(sim);
  const long steps = std::lround(duration / scenario.sim.dt);
  for (long k = 1; k <= steps; ++k) {
    sim.step();
    monitor.observe(sim);
    if (trace && (k % every == 0 || k == steps)) trace->write_row(sim);
    if (!sim.finite()) {
      std::cerr << "mmsim-headless: internal error: the state became non-finite at t = " << sim.time()
                << " s; no trace was written\n";
      return 1;
    }
  }
  if (trace_file) trace_file->commit();

  CoopSummary summary = monitor.summary();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (format == "json") {
    std::cout << coop_summary_json(summary) << "\n";
  } else {
    std::cout << "scenario         " << scenario.name << " (" << scenario.source << ", "
              << scenario.robots.size() << " robots)\n"
              << coop_summary_text(summary);
  }
  std::cout.flush();
  if (!std::cout) throw IoError("writing the summary to standard output failed");
  return 0;
}

}  // namespace mm::cli

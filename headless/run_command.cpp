// mmsim-headless run [SCENARIO] [--set KEY=VALUE]... [--duration S]
//                    [--trace FILE.csv] [--trace-every N] [--summary text|json|csv] [--plot FILE.png]
//                    [--sample I [--seed S] [--vary KEY=LO:HI]... [--margin M] [--target-radius R]]
// One loop for any run: a single robot (N = 1) or robots that carry an
// object. The trace and the summary take their form from the run
// (core/sim/trace_writer.hpp, core/sim/summary_format.hpp); --plot draws
// render --plot's chart of the run (offscreen/plot_image.hpp), no frames.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/io/run_loader.hpp"
#include "core/util/input_error.hpp"
#include "core/sim/summary_format.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/progress.hpp"
#include "offscreen/plot_image.hpp"
#include "render_options.hpp"
#include "sample_replay.hpp"
#include "world/monitored_run.hpp"

namespace mm::headless {

int run_command(const std::vector<std::string>& argv) {
  std::vector<std::string> options = {"duration", "trace", "trace-every", "summary", "sample", "samples", "plot"};
  options.insert(options.end(), sample_options().begin(), sample_options().end());
  const Args a = parse_args(argv, options, {});
  // --sample I: sample I of the sweep with the same arguments.
  const std::optional<SampleReplay> replay = sample_replay(a);
  const RunSpec spec = replay ? replay->run : load_run_arg(a.scenario, a.sets);
  show_warnings(spec.warnings, a.has("strict"), "mmsim-headless");
  const double duration = a.get_positive("duration", spec.sim.duration);
  if (duration / spec.sim.dt > 1e10) {
    throw InputError("--duration", "option '--duration " + a.get("duration", "") + "': more than 1e10 steps of sim.dt");
  }
  const long every = a.get_count("trace-every", 1);
  const std::string format = a.get("summary", "text");
  if (format != "text" && format != "json" && !(format == "csv" && replay)) {
    throw InputError("--summary", "option '--summary " + format + "': expected text or json (or csv, with --sample)");
  }

  // Open the output before the run, so an unwritable path fails at once.
  std::unique_ptr<AtomicFile> trace_file;
  std::optional<TraceWriter> trace;
  if (a.has("trace")) {
    trace_file = std::make_unique<AtomicFile>(a.get("trace", ""));
    trace.emplace(trace_file->stream(), spec);
    trace->write_header();
  }
  std::unique_ptr<AtomicFile> plot_file;
  if (a.has("plot")) plot_file = std::make_unique<AtomicFile>(read_plot_path(a));

  const auto wall0 = std::chrono::steady_clock::now();
  MonitoredRun monitored(spec);
  const Run& run = monitored.run();
  if (trace) trace->write_row(run);
  const long steps = std::lround(duration / spec.sim.dt);
  // --plot: every step of every robot, as render --plot records them.
  std::vector<offscreen::PlotSeries> series(plot_file ? run.num_robots() : 0);
  const auto record = [&] {
    for (int i = 0; i < static_cast<int>(series.size()); ++i) series[static_cast<std::size_t>(i)].record(run.robot(i));
  };
  for (offscreen::PlotSeries& s : series) s.reserve(static_cast<std::size_t>(steps) + 1);
  record();
  // On a terminal, a run that takes more than 2 s shows a bar (steps, rate,
  // ETA) on stderr; elsewhere nothing, as before (core/util/progress.hpp).
  std::optional<Progress> progress;
  if (isatty(fileno(stderr))) progress.emplace("run", steps, stderr, true);
  bool shown = false;
  for (long k = 1; k <= steps; ++k) {
    monitored.step();
    record();
    if (progress && (k & 4095) == 0 && (shown || std::chrono::steady_clock::now() - wall0 > std::chrono::seconds(2))) {
      progress->update(k);
      shown = true;
    }
    if (trace && (k % every == 0 || k == steps)) trace->write_row(run);
    if (!run.finite()) {
      std::cerr << "mmsim-headless: internal error: the state became non-finite at t = " << run.time()
                << " s; no trace was written\n";
      return 1;
    }
  }
  if (progress && shown) progress->finish(steps);
  progress.reset();
  if (trace_file) trace_file->commit();
  if (plot_file) {
    offscreen::PlotInfo info{spec.name, {}, duration};
    for (const RobotSpec& robot : spec.robots) info.robots.push_back(robot.controller);
    offscreen::write_png(*plot_file, offscreen::plot_png(series, info));
  }

  RunSummary summary = monitored.summary();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (format == "csv") {
    std::cout << sample_csv(*replay, summary);
  } else if (format == "json") {
    std::cout << summary_json(summary) << "\n";
  } else {
    std::cout << "scenario         " << spec.name << " (" << spec.source;
    if (spec.num_robots() > 1) std::cout << ", " << spec.num_robots() << " robots";
    std::cout << ")\n";
    if (replay) std::cout << sample_text(*replay);
    std::cout << summary_text(summary);
  }
  std::cout.flush();
  if (!std::cout) throw IoError("writing the summary to standard output failed");
  // A broken guarantee is its own outcome, whatever the convergence.
  return summary.guarantees_kept() ? 0 : kExitGuaranteeBroken;
}

}  // namespace mm::headless

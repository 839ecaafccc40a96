// run --sample I: the scenario of sample I of a sweep with the same
// arguments (SCENARIO, --set, --vary, --seed, --duration, --margin,
// --target-radius), and its result as the sweep's CSV row.
#pragma once

#include <optional>
#include <string>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/sim/run_monitor.hpp"
#include "core/study/sample_run.hpp"
#include "sweep_args.hpp"

namespace mm::headless {

struct SampleReplay {
  study::SweepSpec spec;
  study::SampleSetup setup;
  RunSpec run;  // the sample's run: *setup.run
};

// Empty without --sample; InputError if the sweep options come without it,
// or the sample was rejected (with the sweep's reason).
std::optional<SampleReplay> sample_replay(const Args& a);

// The sweep's column header and this run's row, each ending in '\n'.
std::string sample_csv(const SampleReplay& r, const RunSummary& summary);
// "sample  I (seed S)", the --vary values and each robot's drawn start,
// for the text summary.
std::string sample_text(const SampleReplay& r);

}  // namespace mm::headless

// What a sweep is: the scenario, the --set overrides, the --vary ranges, the
// seed, the sample count and the duration. Sample i of a spec is always the
// same sample, whichever process, thread or shard runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/spec/run_spec.hpp"
#include "core/study/sample_draw.hpp"
#include "core/study/vary.hpp"

namespace mm::study {

struct SweepSpec {
  std::string scenario_arg;       // as for run: a path, a name, or empty for the built-in
  std::vector<Override> sets;     // --set, in order
  std::vector<VaryRange> varies;  // --vary, in order (the order of the draws)
  std::uint64_t seed = 1;
  long samples = 1;
  std::optional<double> duration;  // --duration [s]; otherwise each sample's sim.duration
  SampleSpec draw;
  // Stop each sample once it has settled (--no-early-stop: false); only
  // the steps and wall_s columns depend on it.
  bool early_stop = true;
};

// The run with the --set overrides (InputError if they break a rule), and a
// check that neither --set nor --vary touches what the sweep draws and that
// every --vary range gives a valid run at its midpoint (so a misspelt key
// fails at once, not as a rejected row per sample). Any scenario file: one
// robot, or a transport (each robot's start drawn, sample_draw.hpp).
RunSpec load_sweep_base(const SweepSpec& spec);

// Refuses a duration whose step count could pass 1e10 for some sample (the
// shortest sim.dt and the longest duration a --vary can draw), as run does.
void check_step_count(const SweepSpec& spec, const RunSpec& base);

// One sample, ready to run, or the reason it was rejected.
struct SampleSetup {
  long index = 0;
  std::vector<double> vary_values;  // one per --vary range
  std::optional<RunSpec> run;       // empty: rejected
  std::string reason;               // why it was rejected
};

// base: load_sweep_base(spec). Never throws InputError: a drawn value that
// breaks a rule gives a rejected sample.
SampleSetup build_sample(const SweepSpec& spec, const RunSpec& base, long index);

// The first line of every results file: the sweep's identity (scenario name
// and a hash of its content with the --set overrides, samples, seed,
// duration, distribution, --vary and --set), so that shards and resumed
// files can be checked to belong to the same sweep.
std::string sweep_identity(const SweepSpec& spec, const RunSpec& base);

// Shard `shard` of `count` holds the indices [first, last): contiguous
// blocks, together exactly 0 .. samples - 1.
struct IndexRange {
  long first = 0, last = 0;
};
IndexRange shard_range(long samples, long shard, long count);

}  // namespace mm::study

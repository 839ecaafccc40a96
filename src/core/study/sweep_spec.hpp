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

// --compare KEY=V1,V2,...: every sample run once per value, from the same
// start, drawn under the first value (a start outside another value's
// limits gives that value's row as rejected). Rows go sample by sample and
// value by value: row r is sample r / V under value r % V.
struct CompareSpec {
  std::string key;
  std::vector<std::string> values;  // TOML value text, as --set takes it
  std::string text;                 // as given, for messages and the identity
};
// Throws InputError naming --compare for anything but KEY=V1,V2[,...] with
// at least two distinct values and a key the sweep does not draw.
CompareSpec parse_compare(const std::string& text);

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
  std::optional<CompareSpec> compare;
};

// The rows of a sweep: samples, times the --compare values.
long row_count(const SweepSpec& spec);

// The run with the --set overrides (InputError if they break a rule), and a
// check that neither --set nor --vary touches what the sweep draws and that
// every --vary range gives a valid run at its midpoint (so a misspelt key
// fails at once, not as a rejected row per sample). Any scenario file: one
// robot, or a transport (each robot's start drawn, sample_draw.hpp). With
// --compare, the base is the first value's, and every value must load.
RunSpec load_sweep_base(const SweepSpec& spec);

// Refuses a duration whose step count could pass 1e10 for some sample (the
// shortest sim.dt and the longest duration a --vary can draw), as run does.
void check_step_count(const SweepSpec& spec, const RunSpec& base);

// One sample, ready to run, or the reason it was rejected.
struct SampleSetup {
  long index = 0;                   // the row (= the sample without --compare)
  long sample = 0;                  // the drawn sample
  std::string compare_value;        // --compare: this row's value
  std::vector<double> vary_values;  // one per --vary range
  std::optional<RunSpec> run;       // empty: rejected
  std::string reason;               // why it was rejected
};

// base: load_sweep_base(spec). Never throws InputError: a drawn value that
// breaks a rule gives a rejected sample. With --compare, index is a row.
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

// Runs the samples of a range on K threads. Samples are independent; the
// results are handed to the caller's thread in index order, whatever order
// the threads finish them in, so output does not depend on K.
#pragma once

#include <functional>

#include "core/study/sample_run.hpp"
#include "core/study/sweep_spec.hpp"

namespace mm::study {

struct RunnerHooks {
  // Each result, in index order, on the calling thread. An exception thrown
  // here (e.g. a write that failed) stops the workers and is rethrown.
  std::function<void(const SampleResult&)> on_result;
  // Called at least every `tick_s` while waiting (e.g. to redraw a progress bar).
  std::function<void()> on_tick;
  double tick_s = 0.25;
};

// Runs [range.first, range.last) with `threads` >= 1 workers.
void run_range(const SweepSpec& spec, const RunSpec& base, IndexRange range, int threads, const RunnerHooks& hooks);

}  // namespace mm::study

// Wall time of a short sweep (no world, no trace, no output file): 16
// samples of the paper scenario, 10 s simulated each at dt = 1 ms, on 1 and
// 2 threads. Per sample it is the step cost times 10^4 plus the run
// monitor and the sample's set-up.
#include <benchmark/benchmark.h>

#include "core/study/sweep_runner.hpp"

namespace {

void BM_Sweep(benchmark::State& state) {
  mm::study::SweepSpec spec;
  spec.samples = 16;
  spec.duration = 10.0;
  const mm::RunSpec base = mm::study::load_sweep_base(spec);
  long converged = 0;
  mm::study::RunnerHooks hooks;
  hooks.on_result = [&](const mm::study::SampleResult& r) { converged += r.summary.converged; };
  for (auto _ : state) {
    mm::study::run_range(spec, base, {0, spec.samples}, static_cast<int>(state.range(0)), hooks);
  }
  benchmark::DoNotOptimize(converged);
  state.SetItemsProcessed(state.iterations() * spec.samples);
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * spec.samples) * 1e4, benchmark::Counter::kIsRate);
}
// Wall time, and the CPU time of all threads (the process).
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

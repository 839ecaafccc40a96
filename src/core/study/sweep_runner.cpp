#include "core/study/sweep_runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace mm::study {

void run_range(const SweepSpec& spec, const RunSpec& base, IndexRange range, int threads, const RunnerHooks& hooks) {
  std::atomic<long> next{range.first};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable ready;
  std::map<long, SampleResult> done;  // finished, not yet handed over
  std::exception_ptr worker_error;

  const auto work = [&] {
    try {
      for (long i = next++; i < range.last && !stop; i = next++) {
        SampleResult r = run_sample(build_sample(spec, base, i), spec.duration, spec.early_stop);
        const std::lock_guard<std::mutex> lock(mutex);
        done.emplace(i, std::move(r));
        ready.notify_one();
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!worker_error) worker_error = std::current_exception();
      stop = true;
      ready.notify_one();
    }
  };
  std::vector<std::thread> pool;
  const long count = range.last - range.first;
  for (long t = 0; t < threads && t < count; ++t) pool.emplace_back(work);

  std::exception_ptr error;
  try {
    const auto tick = std::chrono::duration<double>(hooks.tick_s);
    for (long want = range.first; want < range.last;) {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait_for(lock, tick, [&] { return done.count(want) > 0 || worker_error; });
      if (worker_error) break;
      // Hand over everything that is ready in order, outside the lock.
      std::vector<SampleResult> batch;
      for (auto it = done.find(want); it != done.end() && it->first == want; it = done.find(want)) {
        batch.push_back(std::move(it->second));
        done.erase(it);
        ++want;
      }
      lock.unlock();
      for (const SampleResult& r : batch) hooks.on_result(r);
      if (hooks.on_tick) hooks.on_tick();
    }
  } catch (...) {
    error = std::current_exception();
  }
  stop = true;
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (worker_error) std::rethrow_exception(worker_error);
}

}  // namespace mm::study

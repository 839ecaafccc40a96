// Simulation::step() must not touch the heap: every Eigen type on the hot
// path has a fixed capacity (core/model/types.hpp), and nothing else in a
// step owns memory. This binary replaces the global operator new/delete
// (and, with glibc, malloc itself, which Eigen's own heap allocations use)
// with versions that count while counting is switched on, then steps the
// shipped scenarios through all their modes with counting on.
//
// On a failure the backtrace of the first counted allocation is printed, so
// the allocating function can be read off the test output.
#include <gtest/gtest.h>

#include <cxxabi.h>
#include <execinfo.h>

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/sim/run.hpp"
#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"

// Also count malloc/calloc/realloc, forwarding to glibc's allocator. Not
// under a sanitizer, whose runtime owns malloc.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MM_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define MM_SANITIZER 1
#endif
#endif
#if defined(__GLIBC__) && !defined(MM_SANITIZER)
#define MM_COUNT_MALLOC 1
#endif

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

// Backtrace of the first counted allocation.
constexpr int kMaxFrames = 64;
void* g_first_frames[kMaxFrames];
int g_first_depth = 0;
std::atomic<bool> g_have_first{false};
thread_local bool t_in_hook = false;  // the recorder's own allocations are not counted

void note_allocation(std::atomic<long>& counter) {
  if (!g_counting.load(std::memory_order_relaxed) || t_in_hook) return;
  counter.fetch_add(1, std::memory_order_relaxed);
  if (!g_have_first.exchange(true)) {
    t_in_hook = true;
    g_first_depth = backtrace(g_first_frames, kMaxFrames);
    t_in_hook = false;
  }
}

void* counted_new(std::size_t size) {
  note_allocation(g_new_calls);
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = std::malloc(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* counted_new_aligned(std::size_t size, std::align_val_t align) {
  note_allocation(g_new_calls);
  std::size_t a = static_cast<std::size_t>(align);
  if (a < sizeof(void*)) a = sizeof(void*);
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t rounded = size == 0 ? a : (size + a - 1) / a * a;
  for (;;) {
    if (void* p = std::aligned_alloc(a, rounded)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

// ---- The replaceable global allocation functions ----

void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void* operator new(std::size_t size, std::align_val_t al) { return counted_new_aligned(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return counted_new_aligned(size, al); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(size, al);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(size, al);
  } catch (...) {
    return nullptr;
  }
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#ifdef MM_COUNT_MALLOC
// glibc's allocator under its exported names; the minimal set a malloc
// replacement must provide is malloc, free, calloc and realloc.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  note_allocation(g_malloc_calls);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  note_allocation(g_malloc_calls);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  note_allocation(g_malloc_calls);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

namespace mm {
namespace {

// Switches counting on between start() and stop().
class AllocationCounter {
 public:
  void start() {
    warm_up_backtrace();
    g_new_calls = 0;
    g_malloc_calls = 0;
    g_first_depth = 0;
    g_have_first = false;
    g_counting = true;
  }
  void stop() { g_counting = false; }

  long new_calls() const { return g_new_calls; }
  long malloc_calls() const { return g_malloc_calls; }
  long total() const { return new_calls() + malloc_calls(); }

  // The first counted allocation's call stack, one frame a line; call it
  // after stop().
  std::string first_backtrace() const {
    if (!g_have_first || g_first_depth == 0) return "(no allocation recorded)\n";
    std::string out;
    char** lines = backtrace_symbols(g_first_frames, g_first_depth);
    for (int i = 0; i < g_first_depth; ++i) {
      out += "  #" + std::to_string(i) + " " + demangle_line(lines ? lines[i] : "?") + "\n";
    }
    std::free(lines);
    return out;
  }

 private:
  // The first backtrace() loads the unwinder, which allocates.
  static void warm_up_backtrace() {
    static const bool warmed = [] {
      void* frames[4];
      backtrace(frames, 4);
      return true;
    }();
    (void)warmed;
  }

  // "binary(_ZN2mm...+0x1c) [0x...]" -> "mm::...() +0x1c  (binary)".
  static std::string demangle_line(const char* line) {
    const std::string s = line;
    const std::size_t open = s.find('('), plus = s.find('+', open), close = s.find(')', open);
    if (open == std::string::npos || plus == std::string::npos || close == std::string::npos || plus == open + 1) {
      return s;
    }
    const std::string mangled = s.substr(open + 1, plus - open - 1);
    int status = 0;
    char* name = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
    const std::string readable = status == 0 && name ? name : mangled;
    std::free(name);
    return readable + " " + s.substr(plus, close - plus) + "  (" + s.substr(0, open) + ")";
  }
};

// Keeps the compiler from eliding a new/delete pair.
template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

TEST(NoAllocation, CounterSeesEveryForm) {
  struct alignas(64) Wide {
    double v[8];
  };
  AllocationCounter counter;
  counter.start();
  int* one = new int(7);
  escape(one);
  counter.stop();
  EXPECT_EQ(counter.new_calls(), 1);
  delete one;

  counter.start();
  int* many = new int[16];
  escape(many);
  Wide* wide = new Wide;
  escape(wide);
  Wide* wides = new Wide[3];
  escape(wides);
  int* quiet = new (std::nothrow) int(1);
  escape(quiet);
  counter.stop();
  EXPECT_EQ(counter.new_calls(), 4);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(wide) % 64, 0u);
  delete[] many;
  delete wide;
  delete[] wides;
  delete quiet;

  // Nothing is counted while counting is off.
  int* uncounted = new int(3);
  escape(uncounted);
  delete uncounted;
  EXPECT_EQ(counter.new_calls(), 4);
}

// The backtrace of the first allocation names the library function that
// made it: check_conditions builds strings and a vector.
TEST(NoAllocation, BacktraceNamesTheAllocatingFunction) {
  const Scenario sc = load_scenario_arg("paper_3r");
  AllocationCounter counter;
  counter.start();
  const std::vector<Condition> conditions =
      check_conditions(sc.robot, sc.controller, sc.initial, sc.sim.dt, sc.sim.duration);
  counter.stop();
  EXPECT_FALSE(conditions.empty());
  EXPECT_GT(counter.total(), 0);
  const std::string trace = counter.first_backtrace();
  EXPECT_NE(trace.find("mm::check_conditions"), std::string::npos) << trace;
}

#ifdef MM_COUNT_MALLOC
TEST(NoAllocation, CounterSeesEigenHeap) {
  AllocationCounter counter;
  counter.start();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(100);  // Eigen allocates with malloc
  escape(v.data());
  counter.stop();
  EXPECT_GE(counter.malloc_calls(), 1);
  EXPECT_EQ(counter.new_calls(), 0);
}
#endif

// Steps the scenario `steps` times with counting on, after one warm-up
// step, and checks that no allocation happened and that every mode in
// `required_modes` ran.
void expect_steps_do_not_allocate(const std::string& scenario_name, long steps, const std::string& required_modes) {
  // Stepped as every front end steps it: the N = 1 run (sim/run.hpp).
  mm::Run run(load_scenario_arg(scenario_name));
  const Simulation& sim = run.robot(0);
  run.step();

  std::array<long, 4> steps_in_mode{};  // indexed by Mode
  std::array<long, 4> intervals{};      // times each mode was entered
  Mode last = sim.mode().mode;
  AllocationCounter counter;
  counter.start();
  for (long k = 0; k < steps; ++k) {
    run.step();
    const Mode m = sim.mode().mode;
    ++steps_in_mode[static_cast<std::size_t>(m)];
    if (m != last) ++intervals[static_cast<std::size_t>(m)];
    last = m;
  }
  counter.stop();

  std::string visited;
  for (Mode m : {Mode::E, Mode::M, Mode::P, Mode::T}) {
    const std::size_t i = static_cast<std::size_t>(m);
    visited += std::string(1, mode_char(m)) + ": " + std::to_string(steps_in_mode[i]) + " steps, entered " +
               std::to_string(intervals[i]) + " times; ";
  }
  for (Mode m : {Mode::E, Mode::M, Mode::P, Mode::T}) {
    if (required_modes.find(mode_char(m)) == std::string::npos) continue;
    EXPECT_GT(steps_in_mode[static_cast<std::size_t>(m)], 0)
        << scenario_name << ": mode " << mode_char(m) << " never ran (" << visited << ")";
  }
  EXPECT_EQ(counter.total(), 0) << scenario_name << ": " << counter.new_calls() << " operator new and "
                                << counter.malloc_calls() << " malloc calls (operator new included) in " << steps
                                << " steps. First allocation:\n"
                                << counter.first_backtrace();
  std::cout << scenario_name << ": " << visited << "\n";
}

TEST(NoAllocation, StepPaper3r) {
  // Two p intervals in the paper's example, so p is covered too.
  expect_steps_do_not_allocate("paper_3r", 30000, "emtp");
}

TEST(NoAllocation, StepPrismatic4) { expect_steps_do_not_allocate("prismatic_4", 30000, "emt"); }

// A tree takes its own kinematics path; the dual arm turns in p too.
TEST(NoAllocation, StepDualArm) { expect_steps_do_not_allocate("dual_arm", 20000, "emtp"); }
// The cooperative step (every robot's, the shared path rate, the grasp
// references) allocates nothing either, through e, t and m.
TEST(NoAllocation, StepCoopTriangle) {
  mm::Run sim(load_run_arg("coop_triangle"));
  sim.step();
  bool left_e = false;
  AllocationCounter counter;
  counter.start();
  for (long k = 0; k < 30000; ++k) {
    sim.step();
    left_e = left_e || sim.robot(0).mode().mode != Mode::E || sim.robot(1).mode().mode != Mode::E;
  }
  counter.stop();
  EXPECT_TRUE(left_e);
  EXPECT_EQ(counter.total(), 0) << "first allocation:\n" << counter.first_backtrace();
}

}  // namespace
}  // namespace mm

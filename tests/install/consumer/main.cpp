// consumer [SCENARIO [STEPS]]: loads a scenario by name (paper_3r; the
// installed ones through MMSIM_SCENARIO_DIR, docs/library.md), runs STEPS
// steps (1000), prints the file read, the time and the mode.
#include <cstdio>
#include <cstdlib>

#include "core/io/run_loader.hpp"
#include "core/sim/run.hpp"
#include "core/util/input_error.hpp"

int main(int argc, char** argv) {
  try {
    mm::Run run(mm::load_run_arg(argc > 1 ? argv[1] : "paper_3r"));
    const long steps = argc > 2 ? std::atol(argv[2]) : 1000;
    for (long i = 0; i < steps; ++i) run.step();
    std::printf("source %s\nsteps %ld t %.3f mode %c\n", run.spec().source.c_str(), run.step_count(), run.time(),
                mm::mode_char(run.headline_mode()));
    return 0;
  } catch (const mm::InputError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}

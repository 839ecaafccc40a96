// The subcommands on a cooperative scenario (core/coop): the same options,
// outputs and exit codes as on a single-robot one.
#pragma once

#include "core/sim/run_spec.hpp"
#include "headless/cli_args.hpp"

namespace mm::cli {

// a: the parsed arguments of run; scenario loaded from a.scenario, a.sets.
int render_coop(const Args& a, const RunSpec& scenario);

}  // namespace mm::cli

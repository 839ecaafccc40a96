// The subcommands on a cooperative scenario (core/coop): the same options,
// outputs and exit codes as on a single-robot one.
#pragma once

#include "core/coop/coop_scenario.hpp"
#include "headless/cli_args.hpp"

namespace mm::cli {

// a: the parsed arguments of run; scenario loaded from a.scenario, a.sets.
int run_coop(const Args& a, const CoopScenario& scenario);
int render_coop(const Args& a, const CoopScenario& scenario);

}  // namespace mm::cli

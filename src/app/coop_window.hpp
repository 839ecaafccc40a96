// The window's life on a cooperative scenario: the same window, keys, pan,
// zoom and clock as for one robot (run_window.cpp), drawing the coop scene
// (scene/coop_scene.hpp) with the object from the Box2D world, beside the
// cooperative panel (ui/coop_panel.hpp). --exit-after, --trace (the columns
// of mmsim-headless run on the file), --screenshot-on-exit, --paused and
// --size work as for one robot; --record, --print-target-pixel and
// --print-item are single-robot options and are refused (InputError).
#pragma once

#include "app/app_args.hpp"
#include "core/sim/run_spec.hpp"

namespace mm::app {

int run_coop_window(const AppArgs& args, const RunSpec& scenario);

}  // namespace mm::app

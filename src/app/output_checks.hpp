// The window's output options, checked before the scenario is loaded and
// the window opens: a path that cannot be written fails at once, with exit
// 2, instead of at the end of a session. The checks are the writers' own:
// AtomicFile for the files (it creates and removes its temporary), and
// mmsim-headless render's OutputDir for --record's directory (created and
// removed again if this made it), plus a probe file inside it.
#pragma once

#include "app/app_args.hpp"

namespace mm::app {

// Throws IoError "option '--NAME VALUE': WHY" for the first output of args
// that cannot be written.
void check_output_paths(const AppArgs& args);

}  // namespace mm::app

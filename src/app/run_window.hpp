// The window's life: scenario, window, GL, panel, then the frame loop until
// Esc/Q, the window's close button or --exit-after. Throws InputError or
// IoError (exit 2) and NoDisplay (exit 3); returns the exit code otherwise.
#pragma once

#include "app/app_args.hpp"

namespace mm::app {

int run_window(const AppArgs& args);

}  // namespace mm::app

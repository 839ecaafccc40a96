// Command line of the mmsim window:
//   mmsim [SCENARIO] [--set KEY=VALUE]... [--exit-after S] [--trace FILE.csv]
//         [--size WxH] [--screenshot-on-exit FILE.png] [--record DIR]
//         [--dump-params-on-exit FILE.toml] [--paused] [--strict]
//         [--print-target-pixel] [--print-item KEY]... [--echo-input]
//   mmsim --help | --version
// Bad input throws InputError (exit code 2), like mmsim-headless.
#pragma once

#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::app {

struct AppArgs {
  std::string scenario;                 // empty: the built-in paper_3r
  std::vector<Override> sets;           // --set, in order
  double exit_after = -1.0;             // [s] of simulated time; < 0: run until closed
  std::string trace_path;               // empty: no trace
  std::string screenshot_path;          // empty: none on exit
  std::string record_dir;               // --record DIR: record from the start; empty: no
  int width = 1280, height = 720;       // window size [screen points]
  bool paused = false;                  // start paused
  bool print_target_pixel = false;      // print camera and target pixel at start (tests)
  std::vector<std::string> print_item;  // print where the panel draws these fields, in order (tests)
  std::string dump_params_path;         // --dump-params-on-exit: the parameters in force, as a scenario
  bool strict = false;                  // --strict: refuse the scenario's warnings
  bool echo_input = false;              // a stdout line per input taken (tests, app/input_echo.hpp)
  bool restore = false;                 // --restore: open what an unclean exit left (app/session_file.hpp)
  bool help = false;
  bool version = false;  // --version: print the version and the commit, run nothing
};

AppArgs parse_app_args(const std::vector<std::string>& argv);

// The --help text.
const char* app_usage();

}  // namespace mm::app

// mmsim: the interactive window. Thin: arguments, error reporting and exit
// codes; the window's life is in run_window.cpp.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/app_args.hpp"
#include "app/malloc_tuning.hpp"
#include "app/output_checks.hpp"
#include "app/run_window.hpp"
#include "app/window.hpp"
#include "cli/version.hpp"
#include "core/util/input_error.hpp"
#include "core/util/atomic_file.hpp"

int main(int argc, char** argv) {
  mm::app::tune_malloc();
  try {
    const mm::app::AppArgs args = mm::app::parse_app_args(std::vector<std::string>(argv + 1, argv + argc));
    if (args.help) {
      std::cout << mm::app::app_usage();
      return 0;
    }
    if (args.version) {
      std::cout << mm::cli::version_line("mmsim");
      return 0;
    }
    mm::app::check_output_paths(args);
    return mm::app::run_window(args);
  } catch (const mm::InputError& e) {
    std::cerr << "mmsim: error: " << e.what() << "\n";
    return 2;
  } catch (const mm::IoError& e) {
    std::cerr << "mmsim: error: " << e.what() << "\n";
    return 2;
  } catch (const mm::app::NoDisplay& e) {
    std::cerr << "mmsim: " << e.what() << "; use mmsim-headless render SCENARIO --frames DIR for pictures\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "mmsim: internal error: " << e.what() << "\n";
    return 1;
  }
}

// mmsim-headless: the simulator without a window. Its subcommands are the
// command table below (kCommands).
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/util/input_error.hpp"
#include "core/util/atomic_file.hpp"

namespace {

// The command table: the dispatch and the --help text, in one place.
struct Command {
  const char* name;
  const char* usage;  // lines after the name, indented as printed
  int (*run)(const std::vector<std::string>&);
};

const Command kCommands[] = {
    {"run",
     "simulate and print a summary\n"
     "          [--set KEY=VALUE]... [--duration S] [--trace FILE.csv]\n"
     "          [--trace-every N] [--summary text|json|csv]\n"
     "          [--sample I]: sample I of the sweep with the same arguments",
     mm::cli::run_command},
    {"render",
     "write one PNG frame per 1/fps of simulated time (off-screen GL)\n"
     "          --frames DIR [--fps 30] [--size 1280x720] [--duration S]\n"
     "          [--panel] [--plot FILE.png] [--video FILE.mp4] [--resume]\n"
     "          [--set KEY=VALUE]...",
     mm::cli::render_command},
    {"sweep",
     "run N random samples on K threads, one CSV row each (see README)\n"
     "          --samples N --out FILE.csv [--seed S] [--vary KEY=LO:HI]...\n"
     "          [--threads K] [--shard I/M] [--duration S] [--resume] [--set KEY=VALUE]...\n"
     "          [--margin M] [--target-radius R]: the draw of q and of the target",
     mm::cli::sweep_command},
    {"sweep-merge", "OUT.csv SHARD.csv...   join the shards of one sweep", mm::cli::sweep_merge_command},
    {"keys",
     "list every [controller] and [sim] key: symbol, unit, default, rule, meaning\n"
     "          [--markdown]: as docs/parameters.md",
     mm::cli::keys_command},
};

std::string usage() {
  std::string u = "usage: mmsim-headless COMMAND [SCENARIO] [options]\n\ncommands:\n";
  for (const Command& c : kCommands) {
    std::string name = c.name;
    u += "  " + name + std::string(name.size() < 8 ? 8 - name.size() : 1, ' ') + c.usage + "\n";
  }
  return u +
         "\n"
         "SCENARIO is a TOML file or the name of one in assets/scenarios (paper_3r);\n"
         "without it the built-in paper_3r is used. --set overrides any scenario key,\n"
         "e.g. --set controller.rho_switch=3.5 --set joints.1.min=-1.5; in a cooperative\n"
         "scenario ([[robots]], e.g. coop_bar) robot keys are robots.I.KEY (I from 0)\n"
         "--strict (any command): refuse a scenario the load-time conditions warn about;\n"
         "without it each warning is printed once on stderr\n"
         "\n"
         "exit status: 0 success, 2 bad input or unwritable output, 1 internal error,\n"
         "             4 run: a guarantee of the paper was broken (the summary says which)\n";
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG, reported
  // like a full disk, instead of SIGXFSZ killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage();
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    for (const Command& c : kCommands) {
      if (command == c.name) return c.run(args);
    }
    std::cerr << "mmsim-headless: unknown command '" << command << "'\n\n" << usage();
    return 2;
  } catch (const mm::InputError& e) {
    std::cerr << "mmsim-headless: error: " << e.what() << "\n";
    return 2;
  } catch (const mm::IoError& e) {
    std::cerr << "mmsim-headless: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mmsim-headless: internal error: " << e.what() << "\n";
    return 1;
  }
}

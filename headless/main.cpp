// mmsim-headless: the simulator without a window. Its subcommands are the
// command table below (kCommands).
#include <algorithm>
#include <csignal>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/version.hpp"
#include "commands.hpp"
#include "core/util/input_error.hpp"
#include "core/util/atomic_file.hpp"

namespace {

// The command table: the dispatch, the overview (mmsim-headless --help) and
// each command's own --help, in one place.
struct Command {
  const char* name;
  const char* summary;   // what it does, one line
  const char* synopsis;  // the arguments after the name; '\n' between lines
  const char* details;   // notes after the summary in the command's --help, or ""
  int (*run)(const std::vector<std::string>&);
  const char* exits;     // its own exit statuses, for its --help; '\n' between lines
  const char* examples;  // two command lines, for its --help; '\n' between them
};

const Command kCommands[] = {
    {"run", "simulate and print a summary",
     "[SCENARIO] [--set KEY=VALUE]... [--duration S] [--trace FILE.csv]\n"
     "[--trace-every N] [--summary text|json|csv] [--plot FILE.png]\n"
     "[--sample I [--samples N] [--seed S] [--vary KEY=LO:HI]... [--margin M] [--target-radius R]]",
     "--duration S overrides sim.duration [s]; --trace writes every N-th step as CSV\n"
     "(the first and last states always); --summary picks the summary's format;\n"
     "--plot draws the run as a Fig. 8-style chart (as render --plot, no frames).\n"
     "--sample I: sample I of the sweep with the same arguments (see sweep --help);\n"
     "--summary csv (with --sample) prints its row.\n",
     mm::headless::run_command,
     "0 every guarantee kept, 4 a guarantee of the paper broken (the summary says\nwhich), 2 bad input or an "
     "unwritable output, 1 internal error",
     "mmsim-headless run paper_3r --summary json --trace paper.csv\n"
     "mmsim-headless run paper_3r --set controller.rho_switch=3.5 --plot fig8.png"},
    {"render", "write one PNG frame per 1/fps of simulated time (off-screen GL)",
     "[SCENARIO] (--frames DIR | --video FILE | both) [--fps 30] [--size 1280x720]\n"
     "[--duration S] [--panel [--panel-sections LIST] [--print-item KEY]...] [--plot FILE.png]\n"
     "[--resume] [--set KEY=VALUE]...",
     "--frames DIR is created if missing (its parent must exist); frames.json lists\n"
     "the frames. --panel draws the window's panel into each frame (Switching and\n"
     "Joints closed); --panel-sections LIST draws only those sections, open, from\n"
     "simulation,robots,object,reference,switching,joints,conditions,plots,files.\n"
     "--print-item KEY prints where it draws field KEY (section.NAME: a header;\n"
     "panel.end: where its content ends) in the first frame. --plot writes a\n"
     "Fig. 8-style plot; --video FILE.mp4|.webm|.gif pipes the frames to ffmpeg\n"
     "(without --frames, no PNG is written); --resume keeps the valid frames\n"
     "already in DIR.\n",
     mm::headless::render_command,
     "0 success, 2 bad input, an unwritable output or a write that failed (the\nframes written stay; --resume "
     "continues), 1 internal error",
     "mmsim-headless render paper_3r --frames frames --duration 2 --size 640x360 --plot plot.png\n"
     "mmsim-headless render coop_bar --video coop.gif --fps 10 --size 640x360 --panel"},
    {"sweep", "run N random samples on K threads, one CSV row each (docs/headless.md)",
     "[SCENARIO] --samples N --out FILE.csv [--seed S] [--vary KEY=LO:HI]...\n"
     "[--threads K] [--shard I/M] [--duration S] [--resume] [--set KEY=VALUE]...\n"
     "[--margin M] [--target-radius R] [--no-early-stop] [--compare KEY=V1,V2[,...] [--plot FILE.png]]",
     "--threads K: worker threads (0, the default: every core);\n"
     "--margin M and --target-radius R: the draw of q and of the target;\n"
     "--compare runs every sample under each value, from the same start, and prints\n"
     "each value paired with the first (rows: index, sample, KEY, ...); --plot\n"
     "draws each pair's ECDFs of t_converged and histogram of the differences;\n"
     "--shard I/M runs the I-th of M parts (from 0); --resume continues FILE.csv.\n"
     "A sample stops once its run has settled (only steps and wall_s change);\n"
     "--no-early-stop runs every sample to its end.\n",
     mm::headless::sweep_command,
     "0 success, 130 or 143 stopped by Ctrl-C or SIGTERM (--resume continues),\n2 bad input or an unwritable output, 1 "
     "internal error",
     "mmsim-headless sweep --samples 50 --duration 20 --vary controller.rho_switch=3:4.5 --out r.csv\n"
     "mmsim-headless sweep --samples 200 --compare controller.rho_switch=3.5,4.5 --plot c.png --out c.csv"},
    {"sweep-merge", "join the shards of one sweep", "OUT.csv SHARD.csv...", "", mm::headless::sweep_merge_command,
     "0 success, 2 shards that do not fit together or an unwritable output,\n1 internal error",
     "mmsim-headless sweep --samples 10 --shard 0/2 --out part-0.csv\n"
     "mmsim-headless sweep-merge merged.csv part-0.csv part-1.csv"},
    {"sweep-compare", "pair two sweeps' results by sample and compare them", "A.csv B.csv [--plot FILE.png]",
     "Both must draw the same samples (--samples, --seed, --margin, --target-radius).\n"
     "Prints how often each side converged and was faster, the median paired\n"
     "difference of t_converged (B - A) with a bootstrap 95% interval, and each\n"
     "side's violations.\n",
     mm::headless::sweep_compare_command,
     "0 success, 2 files that cannot be read or paired, or an unwritable plot,\n1 internal error",
     "mmsim-headless sweep-compare a.csv b.csv\n"
     "mmsim-headless sweep-compare a.csv b.csv --plot compare.png"},
    {"keys", "list every [controller] and [sim] key: symbol, unit, default, rule, meaning", "[--markdown]",
     "--markdown: every key of a scenario file, as docs/scenario-format.md\n", mm::headless::keys_command,
     "0 success, 2 bad input, 1 internal error",
     "mmsim-headless keys\n"
     "mmsim-headless keys --markdown > scenario-format.md"},
    {"check", "list every load-time condition, and the values that would pass a failed one",
     "[SCENARIO] [--fix OUT.toml] [--set KEY=VALUE]...",
     "Exit 0 when the scenario is accepted, 2 when it is not. --fix OUT.toml writes\n"
     "the nearest accepted scenario, changing only controller keys and q*, and\n"
     "prints the change as --set lines; when only q0, a limit or the geometry can\n"
     "fix it, it writes nothing, names those changes, and exits 2.\n",
     mm::headless::check_command,
     "0 the scenario is accepted, 2 it is refused (or bad input, or --fix found no\nchange), 1 internal error",
     "mmsim-headless check pr_arm --set joints.2.max=0.5\n"
     "mmsim-headless check pr_arm --set joints.2.max=0.5 --fix fixed.toml"},
    {"results", "list every field of a run's summary: unit, scope, outputs, meaning", "[--markdown]",
     "--markdown: the results table, as docs/results.md\n", mm::headless::results_command,
     "0 success, 2 bad input, 1 internal error",
     "mmsim-headless results\n"
     "mmsim-headless results --markdown > results.md"},
};

// text with every line after the first indented by indent spaces.
std::string indent_lines(const std::string& text, std::size_t indent) {
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '\n') out += std::string(indent, ' ');
  }
  return out;
}

const char* kScenarioNotes =
    "SCENARIO is a TOML file or the name of one in assets/scenarios (paper_3r; once\n"
    "installed, PREFIX/share/mmsim/scenarios, or $MMSIM_SCENARIO_DIR first); a name\n"
    "(no '/', no .toml) is looked up there before the working directory. Without it\n"
    "the built-in paper_3r is used. --set overrides any scenario key,\n"
    "e.g. --set controller.rho_switch=3.5 --set joints.2.min=-1.5; in a cooperative\n"
    "scenario ([[robots]], e.g. coop_bar) robot keys are robots.I.KEY (I from 0)\n"
    "--strict (any command): refuse a scenario the load-time conditions warn about;\n"
    "without it each warning is printed once on stderr\n"
    "\n";

const char* kExitNotes =
    "exit status: 0 success, 2 bad input or unwritable output, 1 internal error,\n"
    "             4 run: a guarantee of the paper was broken (the summary says which)\n";

std::string usage() {
  std::string u =
      "usage: mmsim-headless COMMAND [SCENARIO] [options]\n"
      "       mmsim-headless COMMAND --help: the options of COMMAND\n"
      "       mmsim-headless --version: the version and the git commit built\n\ncommands:\n";
  constexpr std::size_t kColumn = 10;  // where the summaries start
  for (const Command& c : kCommands) {
    const std::string name = c.name;
    u += "  " + name + std::string(name.size() + 2 < kColumn ? kColumn - 2 - name.size() : 1, ' ') + c.summary + "\n" +
         std::string(kColumn, ' ') + indent_lines(c.synopsis, kColumn) + "\n";
  }
  return u + "\n" + kScenarioNotes + kExitNotes;
}

// The --help of one command: its synopsis, what it does, its notes, two
// examples and its own exit statuses.
std::string command_usage(const Command& c) {
  const std::string head = std::string("usage: mmsim-headless ") + c.name + " ";
  const bool takes_scenario = std::string_view(c.synopsis).starts_with("[SCENARIO]");
  const std::string exits = "exit status: ";
  return head + indent_lines(c.synopsis, head.size()) + "\n\n" + c.summary + "\n" +
         (*c.details != '\0' ? std::string("\n") + c.details : "") + "\n" + (takes_scenario ? kScenarioNotes : "") +
         "examples:\n  " + indent_lines(c.examples, 2) + "\n\n" + exits + indent_lines(c.exits, exits.size()) + "\n";
}

bool is_help(const std::string& arg) { return arg == "--help" || arg == "-h"; }

}  // namespace

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG, reported
  // like a full disk, instead of SIGXFSZ killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || is_help(args[0]) || (args[0] == "help" && args.size() == 1)) {
    std::cout << usage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << mm::cli::version_line("mmsim-headless");
    return 0;
  }
  // "help COMMAND" is "COMMAND --help".
  if (args[0] == "help") args = {args[1], "--help"};
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    for (const Command& c : kCommands) {
      if (command != c.name) continue;
      // --help anywhere after the command: its usage, and nothing is run.
      if (std::find_if(args.begin(), args.end(), is_help) != args.end()) {
        std::cout << command_usage(c);
        return 0;
      }
      return c.run(args);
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

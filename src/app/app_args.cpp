#include "app/app_args.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "app/bindings.hpp"
#include "cli/cli_args.hpp"
#include "core/util/input_error.hpp"

namespace mm::app {

namespace {

// Window size bounds [screen points].
constexpr int kMinSide = 64, kMaxSide = 16384;

// The key and mouse table (bindings.hpp), as the usage lists it.
std::string bindings_text() {
  const auto row = [](const std::string& input, const char* what) {
    return "  " + input + std::string(input.size() < 25 ? 25 - input.size() : 1, ' ') + what + "\n";
  };
  std::string text = "keys:\n";
  for (const KeyBinding& b : key_bindings()) text += row(b.keys, b.what);
  text += "mouse (one robot; in a cooperative scene a left drag pans):\n";
  for (const MouseBinding& b : mouse_bindings()) {
    if (b.scope != Scope::Coop) text += row(b.input, b.what);
  }
  return text;
}

}  // namespace

AppArgs parse_app_args(const std::vector<std::string>& argv) {
  AppArgs out;
  if (std::find_if(argv.begin(), argv.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
      argv.end()) {
    out.help = true;
    return out;
  }
  if (std::find(argv.begin(), argv.end(), "--version") != argv.end()) {
    out.version = true;
    return out;
  }
  const cli::Args a = cli::parse_args(
      argv, {"exit-after", "trace", "size", "screenshot-on-exit", "record", "dump-params-on-exit", "print-item"},
      {"paused", "print-target-pixel", "echo-input", "restore"});
  out.scenario = a.scenario;
  out.sets = a.sets;
  out.print_item = a.print_items;  // --print-item repeats: the shared reader keeps them in order
  out.exit_after = a.get_positive("exit-after", -1.0);
  // An output option with an empty value would silently write nothing.
  for (const char* option : {"trace", "screenshot-on-exit", "record", "dump-params-on-exit"}) {
    if (a.has(option) && a.get(option, "").empty()) {
      throw InputError(std::string("--") + option,
                       std::string("option '--") + option + "' needs a file or directory name");
    }
  }
  for (const std::string& key : out.print_item) {
    if (key.empty()) throw InputError("--print-item", "option '--print-item' needs a key, e.g. controller.rho_switch");
  }
  out.trace_path = a.get("trace", "");
  out.screenshot_path = a.get("screenshot-on-exit", "");
  out.record_dir = a.get("record", "");
  if (a.has("size")) cli::parse_size(a.get("size", ""), kMinSide, kMaxSide, out.width, out.height);
  out.paused = a.has("paused");
  out.print_target_pixel = a.has("print-target-pixel");
  out.dump_params_path = a.get("dump-params-on-exit", "");
  out.echo_input = a.has("echo-input");
  out.restore = a.has("restore");
  if (out.restore && !out.scenario.empty()) {
    throw InputError("--restore", "option '--restore' opens the last session's parameters; give no SCENARIO (" +
                                      out.scenario + ") with it");
  }
  out.strict = a.has("strict");
  return out;
}

const char* app_usage() {
  static const std::string text =
      std::string(
          "usage: mmsim [SCENARIO] [--set KEY=VALUE]... [options]\n"
          "\n"
          "Interactive simulator window: the robot, its controller's modes and a live panel.\n"
          "SCENARIO is a TOML file or the name of one in assets/scenarios (paper_3r; once\n"
          "installed, PREFIX/share/mmsim/scenarios, or $MMSIM_SCENARIO_DIR first);\n"
          "without it the built-in paper_3r is used. --set overrides any scenario key.\n"
          "A cooperative scenario (coop_bar, coop_triangle) shows every robot and the object;\n"
          "the panel's editors act on the robot chosen under Robots (--set robots.I.KEY sets\n"
          "them from the command line); it has no target to drag (no --print-target-pixel).\n"
          "\n"
          "options:\n"
          "  --exit-after S             quit after S seconds of SIMULATED time (not wall time)\n"
          "  --trace FILE.csv           write every step, same columns as mmsim-headless run;\n"
          "                             written when the window closes (R restarts it at t = 0)\n"
          "  --size WxH                 window size in screen points (default 1280x720)\n"
          "  --screenshot-on-exit FILE  write the last frame (scene and panel) as a PNG\n"
          "  --record DIR               record a PNG sequence from the start, 30 per simulated\n"
          "                             second, as mmsim-headless render (with frames.json);\n"
          "                             DIR is created if missing (its parent must exist)\n"
          "  --dump-params-on-exit FILE.toml\n"
          "                             on exit, write the parameters in force (limits,\n"
          "                             thresholds, gains, target; not unapplied panel edits)\n"
          "                             as a scenario file that mmsim and mmsim-headless load\n"
          "  --paused                   start paused (Space runs)\n"
          "  --restore                  open the parameters a window that did not exit cleanly\n"
          "                             (killed, crashed) left in $XDG_STATE_HOME/mmsim/\n"
          "                             (~/.local/state/mmsim/): the window keeps them there\n"
          "                             after every applied edit and target drop\n"
          "  --strict                   refuse a scenario that the load-time conditions warn\n"
          "                             about (they are printed on stderr otherwise)\n"
          "  --print-target-pixel       print the camera and the target's window pixel at start\n"
          "  --print-item KEY           print where the panel draws the field of KEY, e.g.\n"
          "                             controller.rho_switch, or robots.1 for the robot\n"
          "                             chooser of a cooperative run (for scripted tests);\n"
          "                             repeat it for more fields, printed in the order given\n"
          "  --echo-input               print a line for every key, wheel notch, button and\n"
          "                             mouse motion once its frame is drawn (scripted tests)\n"
          "  --version                  print the version and the git commit built, and exit\n"
          "  --help, -h                 print this text and exit\n"
          "\n") +
      bindings_text() +
      "\n"
      "The output paths (--trace, --screenshot-on-exit, --record, --dump-params-on-exit)\n"
      "are checked before the window opens.\n"
      "\n"
      "exit status: 0 ok; 2 bad input or an output that cannot be written;\n"
      "             3 no display (use mmsim-headless render SCENARIO --frames DIR)\n";
  return text.c_str();
}

}  // namespace mm::app

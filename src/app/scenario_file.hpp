// The window's scenario files: the name Save writes to and whether it must
// ask first, the write itself (Save and --dump-params-on-exit), and which
// dropped files are opened as scenarios. Plain functions, apart from the
// panel and SDL, so that they can be tested without a window.
#pragma once

#include <string>
#include <vector>

#include "core/sim/run.hpp"

namespace mm::app {

// What Save does with the name in the panel's path field.
struct SavePlan {
  std::string path;      // always ends in ".toml"
  bool confirm = false;  // a regular file of that name exists: ask before overwriting it
};

// name: the panel's path field. Empty or a built-in ("<built-in paper_3r>")
// gives mmsim-scenario.toml; a name without ".toml" gets it appended, so
// that Save never writes an extensionless file that a later run by name
// would take for the scenario (resolve_scenario_path).
SavePlan plan_save(const std::string& name);

// The run with the parameters in force, in the file format (io/
// scenario_writer.hpp, run_to_toml): each robot's scenario as its
// Simulation holds it, live edits included, not the panel's drafts.
std::string text_in_force(const Run& run);
// The same as a spec: run.spec() with each robot's scenario and reference
// as its Simulation holds them.
RunSpec spec_in_force(const Run& run);

// text into path, atomically: the file appears complete or not at all.
// Throws IoError naming path.
void write_scenario_file(const std::string& text, const std::string& path);

// --dump-params-on-exit: writes the run in force (text_in_force) to path,
// "" meaning not asked. On
// failure prints the option, the path and why on stderr and returns false
// (the caller exits 2).
bool dump_params_on_exit(const std::string& path, const Run& running);

// The picker's recent files: path first, once, at most kRecentFiles kept.
// A built-in ("<built-in paper_3r>") is not a file and is not kept.
inline constexpr std::size_t kRecentFiles = 8;
void remember_recent(std::vector<std::string>& recent, const std::string& path);

// A file dropped on the window is opened when it names a .toml file.
bool is_scenario_file_name(const std::string& path);

}  // namespace mm::app

// Resolution of the CLI scenario argument: a path, a scenario name, or
// nothing for the built-in default.
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm {

extern const char kDefaultScenarioToml[];  // generated from assets/scenarios/paper_3r.toml

namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultName = "paper_3r";

// Where named scenarios live: the source tree this was built from, then next
// to an installed or relocated executable.
std::vector<fs::path> scenario_dirs() {
  std::vector<fs::path> dirs;
#ifdef MMSIM_ASSET_DIR
  dirs.emplace_back(fs::path(MMSIM_ASSET_DIR) / "scenarios");
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path() / ".." / "share" / "mmsim" / "scenarios");
    dirs.push_back(exe.parent_path() / "assets" / "scenarios");
  }
  return dirs;
}

std::string known_names(const std::vector<fs::path>& dirs) {
  std::set<std::string> names = {kDefaultName};
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".toml") names.insert(entry.path().stem().string());
    }
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

std::string_view default_scenario_text() { return std::string_view(kDefaultScenarioToml); }

std::string resolve_scenario_path(const std::string& arg) {
  if (arg.empty()) return {};
  std::error_code ec;
  const std::vector<fs::path> dirs = scenario_dirs();
  // A bare name ("paper_3r": no '/', no ".toml") is a scenario's name first:
  // a file of that name in the working directory (one an old Save may have
  // written) must not shadow the shipped scenario.
  const bool bare_name = arg.find('/') == std::string::npos && fs::path(arg).extension() != ".toml";
  if (bare_name) {
    for (const fs::path& dir : dirs) {
      const fs::path candidate = dir / (arg + ".toml");
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
    // The default is compiled in, so its name works even without the assets.
    if (arg == kDefaultName) return {};
  }
  if (fs::is_directory(arg, ec)) {
    throw InputError("", "scenario '" + arg +
                             "' is a directory; expected a TOML file or the name of one in "
                             "assets/scenarios");
  }
  if (fs::exists(arg, ec)) return arg;
  throw InputError("", "scenario '" + arg +
                           "': no such file, and no built-in scenario of that name (known: " + known_names(dirs) + ")");
}

Scenario load_scenario_arg(const std::string& arg, const std::vector<Override>& overrides, DryRun dry_run) {
  const std::string path = resolve_scenario_path(arg);
  if (path.empty()) return load_scenario_text(default_scenario_text(), "<built-in paper_3r>", overrides, dry_run);
  return load_scenario_file(path, overrides, dry_run);
}

}  // namespace mm

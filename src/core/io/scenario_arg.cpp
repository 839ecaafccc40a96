// Resolution of the CLI scenario argument: a path, a scenario name, or
// nothing for the built-in default.
#include <cstdlib>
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

std::string& own_scenario_dir() {
  static std::string dir;
  return dir;
}

// Where named scenarios live (docs/library.md, "How the scenarios are
// found"), in this order:
//   - $MMSIM_SCENARIO_DIR, when set and not empty;
//   - the program's own folder (set_own_scenario_dir: the Python package's);
//   - next to the running executable: BIN/../share/mmsim/scenarios of an
//     installed prefix (wherever it was copied), or assets/scenarios beside
//     a relocated executable;
//   - the source tree's assets/scenarios, only for an executable inside the
//     build tree this library was built in (its programs and tests), so an
//     installed copy never reads the source tree.
std::vector<fs::path> scenario_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("MMSIM_SCENARIO_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  if (!own_scenario_dir().empty()) dirs.emplace_back(own_scenario_dir());
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return dirs;
  const fs::path bin = exe.parent_path();
#ifdef MMSIM_INSTALL_DATA_FROM_BIN
  dirs.push_back((bin / MMSIM_INSTALL_DATA_FROM_BIN / "scenarios").lexically_normal());
#endif
  dirs.push_back(bin / "assets" / "scenarios");
#if defined(MMSIM_BUILD_DIR) && defined(MMSIM_SOURCE_ASSET_DIR)
  const fs::path build = fs::weakly_canonical(MMSIM_BUILD_DIR, ec);
  if (!ec) {
    const fs::path rel = fs::weakly_canonical(exe, ec).lexically_relative(build);
    if (!ec && !rel.empty() && *rel.begin() != "..") dirs.emplace_back(fs::path(MMSIM_SOURCE_ASSET_DIR) / "scenarios");
  }
#endif
  return dirs;
}

std::set<std::string> names_in(const std::vector<fs::path>& dirs) {
  std::set<std::string> names = {kDefaultName};
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".toml") names.insert(entry.path().stem().string());
    }
  }
  return names;
}

std::string known_names(const std::vector<fs::path>& dirs) {
  std::string list;
  for (const std::string& name : names_in(dirs)) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

void set_own_scenario_dir(const std::string& dir) { own_scenario_dir() = dir; }

std::string_view default_scenario_text() { return std::string_view(kDefaultScenarioToml); }

std::vector<std::string> scenario_names() {
  const std::set<std::string> names = names_in(scenario_dirs());
  return {names.begin(), names.end()};
}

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

Scenario load_scenario_arg(const std::string& arg, const std::vector<Override>& overrides, LoadFor load_for) {
  const std::string path = resolve_scenario_path(arg);
  if (path.empty()) return load_scenario_text(default_scenario_text(), "<built-in paper_3r>", overrides, load_for);
  return load_scenario_file(path, overrides, load_for);
}

}  // namespace mm

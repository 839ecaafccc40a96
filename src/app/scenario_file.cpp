#include "app/scenario_file.hpp"

#include <algorithm>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <system_error>

#include "core/io/scenario_writer.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::app {

namespace {

constexpr const char* kDefaultSaveName = "mmsim-scenario.toml";

bool ends_with_toml(const std::string& path) { return std::filesystem::path(path).extension() == ".toml"; }

}  // namespace

SavePlan plan_save(const std::string& name) {
  SavePlan plan;
  if (name.empty() || name.front() == '<' || name.back() == '/') {
    plan.path = name.empty() || name.front() == '<' ? kDefaultSaveName : name + kDefaultSaveName;
  } else {
    plan.path = ends_with_toml(name) ? name : name + ".toml";
  }
  std::error_code ec;
  plan.confirm = std::filesystem::is_regular_file(plan.path, ec);
  return plan;
}

RunSpec spec_in_force(const Run& run) {
  RunSpec spec = run.spec();
  for (int i = 0; i < run.num_robots(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    spec.robots[k] = run.robot(i).robot_spec();
    spec.references[k] = run.robot(i).path();
  }
  return spec;
}

std::string text_in_force(const Run& run) { return run_to_toml(spec_in_force(run)); }

void write_scenario_file(const std::string& text, const std::string& path) {
  AtomicFile file(path);
  file.stream() << text;
  file.commit();
}

bool dump_params_on_exit(const std::string& path, const Run& running) {
  if (path.empty()) return true;
  try {
    write_scenario_file(text_in_force(running), path);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmsim: error: option '--dump-params-on-exit %s': %s\n", path.c_str(), e.what());
    return false;
  }
}

bool is_scenario_file_name(const std::string& path) { return ends_with_toml(path); }

void remember_recent(std::vector<std::string>& recent, const std::string& path) {
  if (path.empty() || path.front() == '<') return;
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kRecentFiles) recent.resize(kRecentFiles);
}

}  // namespace mm::app

#include "app/scenario_file.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <system_error>

#include "core/scenario/scenario_writer.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::app {

namespace {

constexpr const char* kDefaultSaveName = "mmsim-scenario.toml";

bool ends_with_toml(const std::string& path) {
  return std::filesystem::path(path).extension() == ".toml";
}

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

void write_scenario_file(const Scenario& scenario, const std::string& path) {
  AtomicFile file(path);
  file.stream() << scenario_to_toml(scenario);
  file.commit();
}

bool dump_params_on_exit(const std::string& path, const Scenario& running) {
  if (path.empty()) return true;
  try {
    write_scenario_file(running, path);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmsim: error: option '--dump-params-on-exit %s': %s\n", path.c_str(), e.what());
    return false;
  }
}

bool is_scenario_file_name(const std::string& path) { return ends_with_toml(path); }

}  // namespace mm::app

#include "app/scenario_file.hpp"

#include <cstdio>
#include <exception>

#include "core/scenario/scenario_writer.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::app {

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

}  // namespace mm::app

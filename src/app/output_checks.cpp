#include "app/output_checks.hpp"

#include <string>

#include "core/util/atomic_file.hpp"
#include "core/util/output_dir.hpp"

namespace mm::app {

namespace {

// Runs probe, which throws IoError if value cannot be written, and puts
// the option and its value in front of the reason.
template <class Probe>
void check(const char* option, const std::string& value, Probe probe) {
  if (value.empty()) return;  // not given
  try {
    probe();
  } catch (const IoError& e) {
    throw IoError(std::string("option '") + option + " " + value + "': " + e.what());
  }
}

void check_file(const char* option, const std::string& path) {
  check(option, path, [&] { AtomicFile probe(path); });  // never committed: leaves nothing
}

}  // namespace

void check_output_paths(const AppArgs& args) {
  check_file("--trace", args.trace_path);
  check_file("--screenshot-on-exit", args.screenshot_path);
  check_file("--dump-params-on-exit", args.dump_params_path);
  check("--record", args.record_dir, [&] {
    OutputDir dir(args.record_dir);
    // The frames and frames.json go in here: a directory without write
    // permission fails now.
    AtomicFile probe(dir.file("frames.json"));
  });
}

}  // namespace mm::app

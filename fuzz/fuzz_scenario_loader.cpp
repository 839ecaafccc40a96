// libFuzzer target: arbitrary bytes as a scenario file. A clean InputError is
// the expected end of bad input; any other exception, a sanitizer report, or
// a scenario that passed validation but holds a NaN (or goes non-finite in a
// short run) is a bug.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "fuzz/scenario_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Scenario scenario;
  try {
    scenario = mm::load_scenario_text(text, "fuzz.toml", {});
  } catch (const mm::InputError& e) {
    if (std::string_view(e.what()).empty()) mm::fuzz::report_bug("InputError without a message");
    return 0;
  } catch (const std::exception& e) {
    mm::fuzz::report_bug(std::string("not an InputError: ") + e.what());
  }
  const std::string wrong = mm::fuzz::check_loaded_scenario(scenario);
  if (!wrong.empty()) mm::fuzz::report_bug(wrong);
  return 0;
}

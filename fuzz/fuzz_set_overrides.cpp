// libFuzzer target: the input is a list of --set arguments, one per line,
// each parsed by parse_override and applied in order to the built-in paper
// scenario. As for the loader, a clean InputError is expected, anything else
// is a bug.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>
#include <vector>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "fuzz/scenario_invariants.hpp"

namespace {

constexpr std::size_t kMaxOverrides = 16;  // more adds nothing but time

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  mm::Scenario scenario;
  try {
    std::vector<mm::Override> overrides;
    while (!rest.empty() && overrides.size() < kMaxOverrides) {
      const std::size_t nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
      overrides.push_back(mm::parse_override(line));
    }
    scenario = mm::load_scenario_text(mm::default_scenario_text(), "<built-in paper_3r>", overrides);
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

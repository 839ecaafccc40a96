#include "sampling.hpp"

namespace mm::testing {

Scenario draw_sample(const Scenario& base, std::uint64_t seed, std::uint64_t index, const SampleSpec& spec) {
  Scenario s = base;
  study::draw_initial(s, s.path, seed, index, spec);
  return s;
}

}  // namespace mm::testing

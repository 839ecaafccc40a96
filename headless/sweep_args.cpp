#include <algorithm>
#include "sweep_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/util/input_error.hpp"

namespace mm::headless {

const std::vector<std::string>& sample_options() {
  static const std::vector<std::string> names = {"seed", "vary", "duration", "margin", "target-radius"};
  return names;
}

std::uint64_t get_index(const Args& a, const std::string& name, std::uint64_t fallback) {
  if (!a.values.count(name)) return fallback;
  const std::string& text = a.values.at(name);
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
    throw InputError("--" + name,
                     "option '--" + name + " " + text + "': expected a whole number >= 0 (at most 2^64 - 1)");
  }
  return v;
}

study::SweepSpec sweep_spec_from(const Args& a, long samples) {
  study::SweepSpec spec;
  spec.scenario_arg = a.scenario;
  spec.sets = a.sets;
  for (const std::string& v : a.varies) spec.varies.push_back(study::parse_vary(v));
  spec.seed = get_index(a, "seed", 1);
  spec.samples = samples;
  if (a.values.count("duration")) spec.duration = a.get_positive("duration", 0.0);
  spec.draw.target_radius = a.get_positive("target-radius", spec.draw.target_radius);
  if (a.values.count("margin")) {
    const std::string& text = a.values.at("margin");
    char* end = nullptr;
    const double m = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(m) || m < 0) {
      throw InputError("--margin", "option '--margin " + text + "': expected a finite number >= 0");
    }
    spec.draw.margin = m;
  }
  return spec;
}

}  // namespace mm::headless

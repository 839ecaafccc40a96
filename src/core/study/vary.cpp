#include "core/study/vary.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/util/input_error.hpp"
#include "core/study/sample_draw.hpp"
#include "core/util/number_text.hpp"

namespace mm::study {

namespace {

bool parse_number(std::string_view s, double& out) {
  const std::string text(s);
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(out);
}

}  // namespace

VaryRange parse_vary(std::string_view arg) {
  VaryRange r;
  r.text = std::string(arg);
  const size_t eq = arg.find('=');
  const size_t colon = arg.find(':', eq == std::string_view::npos ? 0 : eq);
  const auto fail = [&](const std::string& rule) {
    throw InputError(r.key.empty() ? "--vary" : r.key, "--vary " + r.text + ": " + rule);
  };
  if (eq == std::string_view::npos || eq == 0 || colon == std::string_view::npos) {
    fail("expected KEY=LO:HI, e.g. controller.rho_switch=3:4.5");
  }
  r.key = std::string(arg.substr(0, eq));
  if (!parse_number(arg.substr(eq + 1, colon - eq - 1), r.lo) || !parse_number(arg.substr(colon + 1), r.hi)) {
    fail("LO and HI must be finite numbers");
  }
  if (r.lo > r.hi) fail("LO must be <= HI");
  if (is_drawn_key(r.key)) {
    fail(
        "the sweep draws the initial joints, heading and target (in a transport, each robot's joints, heading and "
        "platform) itself; vary another key");
  }
  return r;
}

bool is_drawn_key(std::string_view key) {
  // A transport's robot I: robots.I.joints.J.q0 and robots.I.platform's x,
  // y and theta (placed so that the EE starts on its grasp point).
  if (key.substr(0, 7) == "robots.") {
    const std::size_t dot = key.find('.', 7);
    if (dot == std::string_view::npos) return false;
    const std::string_view own = key.substr(dot + 1);
    return own == "platform" || own == "platform.x" || own == "platform.y" || own == "platform.theta" ||
           (own.substr(0, 7) == "joints." && own.size() >= 3 && own.substr(own.size() - 3) == ".q0");
  }
  const auto starts = [&](std::string_view p) { return key.substr(0, p.size()) == p; };
  const auto ends = [&](std::string_view s) {
    return key.size() >= s.size() && key.substr(key.size() - s.size()) == s;
  };
  return key == "platform.theta" || key == "target" || key == "path" || starts("target.") || starts("path.") ||
         (starts("joints.") && ends(".q0"));
}

std::vector<double> draw_vary(const std::vector<VaryRange>& ranges, std::uint64_t seed, std::uint64_t index) {
  std::vector<double> values;
  if (ranges.empty()) return values;
  std::mt19937_64 rng = sample_generator(seed, index, 1);
  for (const VaryRange& r : ranges) values.push_back(r.lo + (r.hi - r.lo) * unit_uniform(rng));
  return values;
}

std::vector<Override> vary_overrides(const std::vector<VaryRange>& ranges, const std::vector<double>& values) {
  std::vector<Override> out;
  for (size_t i = 0; i < ranges.size(); ++i) out.push_back({ranges[i].key, exact_number(values[i])});
  return out;
}

std::string exact_number(double v) { return number_text(v, NumberStyle::TomlFloat); }

}  // namespace mm::study

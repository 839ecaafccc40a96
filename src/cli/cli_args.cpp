#include <cerrno>
#include "cli/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "core/util/input_error.hpp"

namespace mm::cli {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
                const std::vector<std::string>& flag_options) {
  Args a;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      if (!a.scenario.empty()) {
        throw InputError(arg, "unexpected argument '" + arg + "': only one SCENARIO is allowed");
      }
      a.scenario = arg;
      continue;
    }
    std::string name = arg.substr(2), value;
    const size_t eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    // --strict belongs to every command: warnings become refusals.
    if (name == "strict" || contains(flag_options, name)) {
      if (inline_value) throw InputError(arg, "option '--" + name + "' takes no value (given '" + arg + "')");
      a.flags.push_back(name);
      continue;
    }
    if (name != "set" && !contains(value_options, name)) {
      throw InputError(arg, "unknown option '--" + name + "' (see --help)");
    }
    if (!inline_value) {
      if (i + 1 >= argv.size()) throw InputError(arg, "option '--" + name + "' needs a value");
      value = argv[++i];
    }
    if (name == "set") {
      a.sets.push_back(parse_override(value));
    } else if (name == "vary") {
      a.varies.push_back(value);
    } else if (name == "print-item") {
      a.print_items.push_back(value);
    } else {
      a.values[name] = value;
    }
  }
  return a;
}

void show_warnings(const std::vector<std::string>& warnings, bool strict, const char* program) {
  if (strict && !warnings.empty()) {
    throw InputError("--strict", warnings.front() + " [a warning, refused under --strict]");
  }
  for (const std::string& w : warnings) std::cerr << program << ": warning: " << w << "\n";
}

void parse_size(const std::string& text, int min_side, int max_side, int& width, int& height) {
  // One side: 1 to 5 decimal digits, within the bounds.
  const auto side = [&](const std::string& s, int& out) {
    if (s.empty() || s.size() > 5) return false;
    for (const char c : s) {
      if (c < '0' || c > '9') return false;
    }
    out = std::stoi(s);
    return out >= min_side && out <= max_side;
  };
  const size_t x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !side(text.substr(0, x), w) || !side(text.substr(x + 1), h)) {
    throw InputError("--size", "option '--size " + text + "': expected WIDTHxHEIGHT in pixels, each from " +
                                   std::to_string(min_side) + " to " + std::to_string(max_side) + ", e.g. 1280x720");
  }
  width = w;
  height = h;
}

bool Args::has(const std::string& name) const { return values.count(name) > 0 || contains(flags, name); }

std::string Args::get(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

double Args::get_positive(const std::string& name, double fallback) const {
  const auto it = values.find(name);
  if (it == values.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0) {
    throw InputError("--" + name, "option '--" + name + " " + it->second + "': expected a finite number > 0");
  }
  return v;
}

long Args::get_count(const std::string& name, long fallback) const {
  const auto it = values.find(name);
  if (it == values.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0' || v < 1 || errno == ERANGE) {
    throw InputError("--" + name,
                     "option '--" + name + " " + it->second + "': expected a whole number >= 1 that fits in 64 bits");
  }
  return v;
}

}  // namespace mm::cli

// A small argument reader for mmsim-headless: positional SCENARIO, repeated
// --set KEY=VALUE, and command-specific --options. Every error is an
// InputError that names the option.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::cli {

struct Args {
  std::string scenario;                       // empty: the built-in default
  std::vector<Override> sets;                 // --set, in order
  std::vector<std::string> varies;            // --vary, in order (where the command takes it)
  std::vector<std::string> print_items;       // --print-item, in order (where the command takes it)
  std::map<std::string, std::string> values;  // --name VALUE
  std::vector<std::string> flags;             // --name (no value)

  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback) const;
  double get_positive(const std::string& name, double fallback) const;
  long get_count(const std::string& name, long fallback) const;  // integer >= 1
};

// "--size WxH": width and height in pixels, each in [min_side, max_side];
// throws InputError naming the option and the rule.
void parse_size(const std::string& text, int min_side, int max_side, int& width, int& height);

// Prints each of a loaded scenario's warnings once on stderr, as
// "PROGRAM: warning: FILE:LINE: key 'K': RULE (NUMBERS)"; with --strict
// (strict: the flag every command takes) throws InputError for the first instead.
void show_warnings(const std::vector<std::string>& warnings, bool strict, const char* program);

// value_options / flag_options (--strict is always accepted): the names this command accepts, without "--".
Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
                const std::vector<std::string>& flag_options);

}  // namespace mm::cli

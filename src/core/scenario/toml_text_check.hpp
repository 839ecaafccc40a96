// A check of scenario text before it reaches the TOML parser, for the one
// place where the parser itself is unsafe: toml++ 3.3 (Debian 12) classifies
// some non-ASCII code points (e.g. U+00E9, U+2D3E, U+FE7F) as "unreachable"
// in its whitespace test, which is undefined behaviour. It runs that test
// on characters outside strings, inside quoted keys and after a line-ending
// backslash, so those are refused here with a clear message. Non-ASCII text
// stays allowed where TOML allows it and the parser never tests it: in
// comments and in string values (e.g. name = "Über").
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mm::scenario_io {

struct UnsafeChar {
  int line = 0;          // 1-based
  std::string what;      // "U+00E9" (or "byte 0xFF" if not UTF-8)
  std::string rule;      // "outside a string or comment: ..."
};

// The first character the parser must not see, if any.
std::optional<UnsafeChar> find_unsafe_char(std::string_view text);

// Throws InputError "source:line: character U+XXXX <rule>".
void check_toml_text(std::string_view text, const std::string& source);

}  // namespace mm::scenario_io

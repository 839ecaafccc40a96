// A check of scenario text before it reaches the TOML parser, for the one
// place where the parser itself is unsafe: toml++ 3.3 (Debian 12) classifies
// some non-ASCII code points (e.g. U+00E9, U+2D3E, U+FE7F) as "unreachable"
// in its whitespace test, which is undefined behaviour. It runs that test
// on characters outside strings, inside quoted keys and after a line-ending
// backslash, so those are refused here with a clear message. Non-ASCII text
// stays allowed in comments and in basic strings (e.g. name = "Über"), and
// is handed to the parser escaped, so that it never sees a non-ASCII byte.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mm::scenario_io {

struct UnsafeChar {
  int line = 0;      // 1-based
  std::string what;  // "U+00E9" (or "byte 0xFF" if not UTF-8)
  std::string rule;  // "outside a string or comment: ..."
};

// The text as the parser gets it, pure ASCII: non-ASCII characters in basic
// ("...") strings become \uXXXX escapes (the same value), those in comments
// '?'; or the first character that cannot be passed on that way (outside
// strings and comments, in a quoted key, after a backslash, in a literal
// '...' string, or not UTF-8). The parser then never meets a non-ASCII
// byte, whatever it makes of the text, even where this scanner's reading
// of it differs from the parser's.
struct ParserText {
  std::string text;
  std::optional<UnsafeChar> unsafe;
};
ParserText to_parser_text(std::string_view text);

// The first character the parser must not see, if any.
std::optional<UnsafeChar> find_unsafe_char(std::string_view text);

// The ASCII text for the parser; throws InputError
// "source:line: character U+XXXX <rule>".
std::string check_toml_text(std::string_view text, const std::string& source);

}  // namespace mm::scenario_io

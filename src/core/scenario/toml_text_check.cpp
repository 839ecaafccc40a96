#include "core/scenario/toml_text_check.hpp"

#include <cstdio>

#include "core/scenario/input_error.hpp"

namespace mm::scenario_io {

namespace {

// "U+00E9", or "byte 0xFF" where the bytes are not UTF-8.
std::string describe_char(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const int extra = lead >= 0xF0 && lead < 0xF8   ? 3
                    : lead >= 0xE0 && lead < 0xF0 ? 2
                    : lead >= 0xC0 && lead < 0xE0 ? 1
                                                  : 0;
  unsigned long cp = lead & (0x3Fu >> extra);
  bool ok = extra > 0 && i + static_cast<std::size_t>(extra) < text.size();
  for (int k = 1; ok && k <= extra; ++k) {
    const unsigned char b = byte(i + static_cast<std::size_t>(k));
    ok = (b & 0xC0) == 0x80;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  char out[24];
  if (ok) {
    std::snprintf(out, sizeof out, "U+%04lX", cp);
  } else {
    std::snprintf(out, sizeof out, "byte 0x%02X", lead);
  }
  return out;
}

// Thrown inside the scanner, caught in find_unsafe_char.
struct Found {
  UnsafeChar c;
};

[[noreturn]] void refuse(int line, std::string_view text, std::size_t at, const char* rule) {
  throw Found{{line, describe_char(text, at), rule}};
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

class Scanner {
 public:
  explicit Scanner(std::string_view text) : t_(text) {}

  void run() {
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        ++line_;
        header_line_ = false;
        line_start_ = true;
        prev_ = c;
        ++i_;
        continue;
      }
      if (line_start_ && !is_blank(c) && c != '\r') {
        header_line_ = c == '[';
        line_start_ = false;
      }
      if (static_cast<unsigned char>(c) >= 0x80) {
        refuse(line_, t_, i_, "outside a string or comment: TOML allows only ASCII there");
      }
      if (c == '#') {
        skip_comment();
      } else if ((c == '"' || c == '\'') && starts_token()) {
        string(c, prev_ == '.');
        prev_ = c;
      } else {
        prev_ = c;
        ++i_;
      }
    }
  }

 private:
  bool at(std::string_view s) const { return t_.substr(i_, s.size()) == s; }

  // A quote opens a string only where a token starts; inside a bare token
  // (2.x'y) the parser reads on through it to the next value terminator.
  bool starts_token() const {
    return prev_ == '\0' || is_blank(prev_) || prev_ == '\n' || prev_ == '\r' || prev_ == '=' ||
           prev_ == '[' || prev_ == ',' || prev_ == '{' || prev_ == '.';
  }

  void skip_comment() {
    while (i_ < t_.size() && t_[i_] != '\n') ++i_;
  }

  // From the opening quote to past the closing one. Non-ASCII inside is
  // fine in a value; a key (followed by '=' or '.', after a '.', or in a
  // [table] header) must be ASCII.
  void string(char quote, bool after_dot) {
    const bool multi = at(quote == '"' ? "\"\"\"" : "'''");
    const bool basic = quote == '"';
    std::size_t first_non_ascii = std::string_view::npos;
    int non_ascii_line = 0;
    i_ += multi ? 3 : 1;
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        if (!multi) return;  // unterminated: the parser reports it
        ++line_;
        ++i_;
        continue;
      }
      if (basic && c == '\\') {
        escape(multi);
        continue;
      }
      if (c == quote && (!multi || at(quote == '"' ? "\"\"\"" : "'''"))) {
        i_ += multi ? 3 : 1;
        if (first_non_ascii != std::string_view::npos && (after_dot || is_key())) {
          refuse(non_ascii_line, t_, first_non_ascii,
                 "in a quoted key: keys must be ASCII");
        }
        return;
      }
      if (static_cast<unsigned char>(c) >= 0x80 && first_non_ascii == std::string_view::npos) {
        first_non_ascii = i_;
        non_ascii_line = line_;
      }
      ++i_;
    }
  }

  // At a backslash in a basic string: the escaped character, or a
  // line-ending backslash and the whitespace it swallows.
  void escape(bool multi) {
    ++i_;
    if (i_ >= t_.size()) return;
    const char c = t_[i_];
    if (static_cast<unsigned char>(c) >= 0x80) {
      refuse(line_, t_, i_, "after a backslash: not an escape sequence");
    }
    if (!multi || !(is_blank(c) || c == '\r' || c == '\n')) {
      ++i_;
      return;
    }
    while (i_ < t_.size() && (is_blank(t_[i_]) || t_[i_] == '\r' || t_[i_] == '\n')) {
      if (t_[i_] == '\n') ++line_;
      ++i_;
    }
    if (i_ < t_.size() && static_cast<unsigned char>(t_[i_]) >= 0x80) {
      refuse(line_, t_, i_,
             "right after a line-ending backslash: start the line with an ASCII character");
    }
  }

  bool is_key() const {
    if (header_line_) return true;
    std::size_t k = i_;
    while (k < t_.size() && is_blank(t_[k])) ++k;
    return k < t_.size() && (t_[k] == '=' || t_[k] == '.');
  }

  std::string_view t_;
  std::size_t i_ = 0;
  int line_ = 1;
  bool header_line_ = false, line_start_ = true;
  char prev_ = '\0';  // the last character outside strings and comments
};

}  // namespace

std::optional<UnsafeChar> find_unsafe_char(std::string_view text) {
  try {
    Scanner(text).run();
  } catch (const Found& f) {
    return f.c;
  }
  return std::nullopt;
}

void check_toml_text(std::string_view text, const std::string& source) {
  if (const std::optional<UnsafeChar> c = find_unsafe_char(text)) {
    throw InputError("", source + ":" + std::to_string(c->line) + ": character " + c->what + " " +
                             c->rule);
  }
}

}  // namespace mm::scenario_io

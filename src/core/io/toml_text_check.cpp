#include "core/io/toml_text_check.hpp"

#include <cstdio>
#include <utility>
#include <vector>

#include "core/util/input_error.hpp"

namespace mm::scenario_io {

namespace {

// The code point of the UTF-8 sequence at text[i] and its length in bytes;
// length 0 where the bytes are not UTF-8.
struct CodePoint {
  unsigned long value = 0;
  std::size_t length = 0;
};
CodePoint decode_utf8(std::string_view text, std::size_t i) {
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
  return ok ? CodePoint{cp, static_cast<std::size_t>(extra) + 1} : CodePoint{};
}

// "U+00E9", or "byte 0xFF" where the bytes are not UTF-8.
std::string describe_char(std::string_view text, std::size_t i) {
  const CodePoint cp = decode_utf8(text, i);
  char out[24];
  if (cp.length > 0) {
    std::snprintf(out, sizeof out, "U+%04lX", cp.value);
  } else {
    std::snprintf(out, sizeof out, "byte 0x%02X", static_cast<unsigned char>(text[i]));
  }
  return out;
}

// A stretch of the text the scanner read as a comment or as the inside of
// a basic ("...") string, [begin, end).
struct Range {
  std::size_t begin = 0, end = 0;
  bool basic_string = false;
};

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
  const std::vector<Range>& ranges() const { return ranges_; }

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
    return prev_ == '\0' || is_blank(prev_) || prev_ == '\n' || prev_ == '\r' || prev_ == '=' || prev_ == '[' ||
           prev_ == ',' || prev_ == '{' || prev_ == '.';
  }

  void skip_comment() {
    const std::size_t begin = i_;
    while (i_ < t_.size() && t_[i_] != '\n') ++i_;
    ranges_.push_back({begin, i_, false});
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
    const std::size_t begin = i_;
    // Where the string ends (at end, or unterminated): its inside is
    // recorded, and a literal string, which cannot escape its characters,
    // may hold no non-ASCII text at all (it would reach the parser as is).
    const auto close = [&](std::size_t end) {
      if (basic) ranges_.push_back({begin, end, true});
      if (!basic && first_non_ascii != std::string_view::npos) {
        refuse(non_ascii_line, t_, first_non_ascii,
               "in a '...' literal string: write non-ASCII text in a \"...\" string");
      }
    };
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        if (!multi) return close(i_);  // unterminated: the parser reports it
        ++line_;
        ++i_;
        continue;
      }
      if (basic && c == '\\') {
        escape(multi);
        continue;
      }
      if (c == quote && (!multi || at(quote == '"' ? "\"\"\"" : "'''"))) {
        const std::size_t end = i_;
        i_ += multi ? 3 : 1;
        if (first_non_ascii != std::string_view::npos && (after_dot || is_key())) {
          refuse(non_ascii_line, t_, first_non_ascii, "in a quoted key: keys must be ASCII");
        }
        return close(end);
      }
      if (static_cast<unsigned char>(c) >= 0x80 && first_non_ascii == std::string_view::npos) {
        first_non_ascii = i_;
        non_ascii_line = line_;
      }
      ++i_;
    }
    close(i_);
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
      refuse(line_, t_, i_, "right after a line-ending backslash: start the line with an ASCII character");
    }
  }

  bool is_key() const {
    if (header_line_) return true;
    std::size_t k = i_;
    while (k < t_.size() && is_blank(t_[k])) ++k;
    return k < t_.size() && (t_[k] == '=' || t_[k] == '.');
  }

  std::string_view t_;
  std::vector<Range> ranges_;  // in text order
  std::size_t i_ = 0;
  int line_ = 1;
  bool header_line_ = false, line_start_ = true;
  char prev_ = '\0';  // the last character outside strings and comments
};

}  // namespace

ParserText to_parser_text(std::string_view text) {
  ParserText out;
  Scanner scanner(text);
  try {
    scanner.run();
  } catch (const Found& f) {
    out.unsafe = f.c;
    return out;
  }
  // Every non-ASCII character the scanner let through is in a comment or a
  // basic string. Whatever the parser then makes of the text, it sees
  // ASCII only: an escape in a string (the same value), '?' in a comment.
  out.text.reserve(text.size());
  const std::vector<Range>& ranges = scanner.ranges();
  std::size_t r = 0;
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) < 0x80) {
      if (c == '\n') ++line;
      out.text.push_back(c);
      ++i;
      continue;
    }
    while (r < ranges.size() && ranges[r].end <= i) ++r;
    const bool inside = r < ranges.size() && ranges[r].begin <= i;
    const CodePoint cp = decode_utf8(text, i);
    if (cp.length == 0) {  // not UTF-8: TOML text must be
      out.unsafe = UnsafeChar{line, describe_char(text, i), "is not UTF-8"};
      return out;
    }
    if (!inside) {  // the scanner refuses these; kept as a guard
      out.unsafe =
          UnsafeChar{line, describe_char(text, i), "outside a string or comment: TOML allows only ASCII there"};
      return out;
    }
    if (ranges[r].basic_string) {
      char escape[16];
      if (cp.value <= 0xFFFF) {
        std::snprintf(escape, sizeof escape, "\\u%04lX", cp.value);
      } else {
        std::snprintf(escape, sizeof escape, "\\U%08lX", cp.value);
      }
      out.text += escape;
    } else {
      out.text.push_back('?');
    }
    i += cp.length;
  }
  return out;
}

std::optional<UnsafeChar> find_unsafe_char(std::string_view text) { return to_parser_text(text).unsafe; }

std::string check_toml_text(std::string_view text, const std::string& source) {
  ParserText p = to_parser_text(text);
  if (p.unsafe) {
    throw InputError(
        "", source + ":" + std::to_string(p.unsafe->line) + ": character " + p.unsafe->what + " " + p.unsafe->rule);
  }
  return std::move(p.text);
}

}  // namespace mm::scenario_io

#include "core/util/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace mm {

std::size_t write_number(char (&buf)[32], double v, NumberStyle style) {
  const auto copy = [&](const char* text) {
    const std::size_t n = std::strlen(text);
    std::memcpy(buf, text, n);
    return n;
  };
  if (std::isnan(v)) return copy("nan");
  if (std::isinf(v)) return copy(v > 0 ? "inf" : "-inf");
  std::to_chars_result r{};
  switch (style) {
    case NumberStyle::Shortest:
    case NumberStyle::TomlFloat:
      r = std::to_chars(buf, buf + sizeof buf, v);
      break;
    // to_chars with a precision in general format is printf's %.Ng.
    case NumberStyle::Digits10:
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
      break;
    case NumberStyle::Digits6:
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
      break;
  }
  std::size_t n = static_cast<std::size_t>(r.ptr - buf);
  if (style == NumberStyle::TomlFloat && std::memchr(buf, '.', n) == nullptr && std::memchr(buf, 'e', n) == nullptr) {
    buf[n++] = '.';
    buf[n++] = '0';
  }
  return n;
}

std::string number_text(double v, NumberStyle style) {
  char buf[32];
  return std::string(buf, write_number(buf, v, style));
}

}  // namespace mm

#include "ui/text_wrap.hpp"

namespace mm::ui {

std::vector<std::string> wrap_at_spaces(std::string_view text, float width,
                                        const std::function<float(std::string_view)>& measure) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t newline = std::min(text.find('\n', start), text.size());
    const std::string_view paragraph = text.substr(start, newline - start);
    std::string line;
    std::size_t i = 0;
    while (i <= paragraph.size()) {
      const std::size_t space = std::min(paragraph.find(' ', i), paragraph.size());
      const std::string_view word = paragraph.substr(i, space - i);
      std::string candidate = line.empty() ? std::string(word) : line + " " + std::string(word);
      if (!line.empty() && measure(candidate) > width) {
        lines.push_back(std::move(line));
        line = std::string(word);
      } else {
        line = std::move(candidate);
      }
      i = space + 1;
    }
    lines.push_back(std::move(line));
    start = newline + 1;
  }
  return lines;
}

}  // namespace mm::ui

// The panel's text wraps at spaces only, so that a number is never split
// (ImGui's own wrapping breaks "0.128385" after "0.").
#include "ui/text_wrap.hpp"

#include "ui/panel.hpp"

#include <gtest/gtest.h>

namespace mm::ui {
namespace {

// One unit a character: the width of a line is its length.
float chars(std::string_view s) { return static_cast<float>(s.size()); }

TEST(WrapAtSpaces, NeverSplitsANumber) {
  const std::string text = "sigma_min(q*) - L_J radius = 0.128385 with L_J = 1.9532 m, 1/rho' = 0.25";
  for (float width = 8; width <= 80; width += 1) {
    const std::vector<std::string> lines = wrap_at_spaces(text, width, chars);
    std::string joined;
    for (const std::string& l : lines) {
      EXPECT_TRUE(l.size() <= width || l.find(' ') == std::string::npos) << "width " << width << ": '" << l << "'";
      EXPECT_FALSE(l.empty()) << "width " << width;
      joined += (joined.empty() ? "" : " ") + l;
      // Each line ends at a word's end: no line ends with "0." of 0.128385.
      EXPECT_NE(l.substr(l.size() >= 2 ? l.size() - 2 : 0), "0.") << "width " << width;
    }
    EXPECT_EQ(joined, text) << "width " << width << ": the words, in order, once each";
  }
}

TEST(WrapAtSpaces, FillsEachLineAndKeepsNewlines) {
  const std::vector<std::string> lines = wrap_at_spaces("aa bb cc dd\nee", 5, chars);
  EXPECT_EQ(lines, (std::vector<std::string>{"aa bb", "cc dd", "ee"}));
  EXPECT_EQ(wrap_at_spaces("0.128385", 3, chars), std::vector<std::string>{"0.128385"});
  EXPECT_EQ(wrap_at_spaces("", 10, chars), std::vector<std::string>{""});
}

// The panel's key hints keep each key with its action at every width: no
// line of the wrap ends with a key ("C") whose action ("centre") starts the
// next, because a no-break space ties the two.
TEST(WrapAtSpaces, KeyHintsKeepEachKeyWithItsAction) {
  const std::string nbsp = "\u00a0";
  const std::string hints = key_help();
  for (const char* pair : {"C\u00a0centre", "F1\u00a0help", "+/-\u00a0speed", "F12\u00a0screenshot"}) {
    EXPECT_NE(hints.find(pair), std::string::npos) << pair;
  }
  for (float width = 4; width <= 120; width += 1) {
    for (const std::string& line : wrap_at_spaces(hints, width, chars)) {
      // Every word of a line is a key and its action.
      std::size_t start = 0;
      while (start < line.size()) {
        std::size_t end = line.find(' ', start);
        if (end == std::string::npos) end = line.size();
        const std::string word = line.substr(start, end - start);
        EXPECT_TRUE(word.empty() || word.find(nbsp) != std::string::npos) << "width " << width << ": '" << word << "'";
        start = end + 1;
      }
    }
  }
}

}  // namespace
}  // namespace mm::ui

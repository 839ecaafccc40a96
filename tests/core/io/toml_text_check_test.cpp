// Text the TOML parser must not see (toml_text_check.hpp), and the inputs
// the fuzz targets found (fuzz_regressions/): each ends in a clean
// InputError naming the source, the line and the character.
#include "core/io/toml_text_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

using scenario_io::find_unsafe_char;

std::string paper_text() { return std::string(default_scenario_text()); }

// Loads text and returns the InputError's message ("" if it loaded).
std::string load_error(const std::string& text, const std::vector<Override>& sets = {}) {
  try {
    load_scenario_text(text, "s.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlTextCheck, NonAsciiOutsideStringsAndCommentsIsRefusedWithItsLine) {
  // U+FE7F, U+00E9 and U+2D3E are among the code points toml++ 3.3 treats
  // as unreachable in its whitespace test (undefined behaviour).
  for (const std::string c : {"\xEF\xB9\xBF", "\xC3\xA9", "\xE2\xB4\xBE"}) {
    const std::string text = "[sim]\ndt = 0.001 " + c + "\n";
    const auto found = find_unsafe_char(text);
    ASSERT_TRUE(found.has_value()) << text;
    EXPECT_EQ(found->line, 2);
    EXPECT_NE(found->rule.find("outside a string or comment"), std::string::npos);
  }
  EXPECT_EQ(find_unsafe_char("x = 1 \xEF\xB9\xBF")->what, "U+FE7F");
  EXPECT_EQ(find_unsafe_char("x = 1 \xC3\xA9")->what, "U+00E9");
  EXPECT_EQ(find_unsafe_char("x = \xFF")->what, "byte 0xFF");  // not UTF-8
  EXPECT_EQ(find_unsafe_char("x = \xC3")->what, "byte 0xC3");  // cut short
}

TEST(TomlTextCheck, NonAsciiInCommentsAndBasicStringsIsAllowed) {
  EXPECT_FALSE(find_unsafe_char("# Über \xEF\xB9\xBF\nname = \"Über\"\n"));
  EXPECT_FALSE(find_unsafe_char("name = \"Ünter\"  # é\n"));
  EXPECT_FALSE(find_unsafe_char("name = \"\"\"a\nÜ\"\"\"\n"));
  EXPECT_FALSE(find_unsafe_char("name = \"a\\\"é\"\n"));  // an escaped quote does not end it
  // A literal string cannot escape it, so it would reach the parser raw.
  EXPECT_NE(find_unsafe_char("name = 'Ünter'\n")->rule.find("literal string"), std::string::npos);
  EXPECT_NE(find_unsafe_char("name = '''a\nÜ'''\n")->rule.find("literal string"), std::string::npos);
  // And such a scenario loads, with its name intact.
  std::string text = paper_text();
  const std::string name_line = "name = \"Paper example, section V\"";
  ASSERT_NE(text.find(name_line), std::string::npos);
  text.replace(text.find(name_line), name_line.size(), "name = \"Über \xEF\xB9\xBF\"  # ü");
  EXPECT_EQ(load_scenario_text(text, "s.toml").name, "Über \xEF\xB9\xBF");
}

TEST(TomlTextCheck, NonAsciiInKeysAndAfterLineEndingBackslashesIsRefused) {
  EXPECT_NE(find_unsafe_char("\"é\" = 1\n")->rule.find("quoted key"), std::string::npos);
  EXPECT_NE(find_unsafe_char("a.'é'.b = 1\n")->rule.find("quoted key"), std::string::npos);
  EXPECT_NE(find_unsafe_char("[a.\"é\"]\n")->rule.find("quoted key"), std::string::npos);
  const auto cont = find_unsafe_char("name = \"\"\"a \\\n   é\"\"\"\n");
  ASSERT_TRUE(cont.has_value());
  EXPECT_EQ(cont->line, 2);
  EXPECT_NE(cont->rule.find("line-ending backslash"), std::string::npos);
  EXPECT_NE(find_unsafe_char("name = \"a\\é\"\n")->rule.find("after a backslash"), std::string::npos);
}

// Inside a bare token the parser reads on through quotes to the next space,
// comma or bracket (found by fuzz_set_overrides): no string starts there.
TEST(TomlTextCheck, AQuoteInsideABareTokenStartsNoString) {
  EXPECT_TRUE(find_unsafe_char("x = [2.m'é', 1]\n"));
  EXPECT_TRUE(find_unsafe_char("x = 2'é'\n"));
  EXPECT_TRUE(find_unsafe_char("x = 2.\"é\"\n"));
  EXPECT_FALSE(find_unsafe_char("x = [\"é\", \"ü\"]\n"));
  EXPECT_FALSE(find_unsafe_char("x = {a = \"é\"}\n"));
}

// What the parser gets is ASCII, whatever the scanner made of the text:
// escapes in basic strings (the same value), '?' in comments. The second
// input is one where toml++ reads a bare token on through a quote that the
// scanner takes for a string (found by fuzz_set_overrides).
TEST(TomlTextCheck, TheParserSeesOnlyAscii) {
  using scenario_io::to_parser_text;
  EXPECT_EQ(to_parser_text("name = \"\xC3\x9C \xF0\x9F\x98\x80\"  # \xC3\xA9\n").text,
            "name = \"\\u00DC \\U0001F600\"  # ?\n");
  const auto odd = to_parser_text("name = 2=\"\"\"1\xD2\x8F.a\n");
  ASSERT_FALSE(odd.unsafe.has_value());
  for (const char c : odd.text) EXPECT_LT(static_cast<unsigned char>(c), 0x80) << odd.text;
  EXPECT_NE(load_error("name = 2=\"\"\"1\xD2\x8F.a\n").find("s.toml:1"), std::string::npos);
}

TEST(TomlTextCheck, LoaderAndSetRefuseUnsafeTextWithAClearMessage) {
  const std::string paper = paper_text();
  EXPECT_EQ(load_error(paper + "\n\xEF\xB9\xBF\n").rfind("s.toml:", 0), 0u);
  const std::string m = load_error(paper + "\n# ok\n\xC3\xA9\n");
  EXPECT_NE(m.find("character U+00E9 outside a string or comment"), std::string::npos) << m;
  const long lines = std::count(paper.begin(), paper.end(), '\n');
  EXPECT_NE(m.find("s.toml:" + std::to_string(lines + 3) + ":"), std::string::npos) << m;

  const std::string s = load_error(paper_text(), {{"name",
                                                   "\xC3\x9C"
                                                   "ber"}});
  EXPECT_NE(s.find("--set name="), std::string::npos) << s;
  EXPECT_NE(s.find("character U+00DC"), std::string::npos) << s;
  EXPECT_NE(s.find("needs quotes"), std::string::npos) << s;
  EXPECT_EQ(load_error(paper_text(), {{"name",
                                       "\"\xC3\x9C"
                                       "ber\""}}),
            "");
}

// Every input a fuzz target found is kept in fuzz_regressions/ and must end
// as an InputError (or load), never crash or throw anything else.
TEST(FuzzRegressions, EveryFoundInputEndsInACleanInputError) {
  const std::filesystem::path dir = std::filesystem::path(MMSIM_TEST_SOURCE_DIR) / "core" / "io" / "fuzz_regressions";
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ++inputs;
    const std::string name = entry.path().filename().string();
    try {
      if (name.rfind("set_", 0) == 0) {  // --set lines, as fuzz_set_overrides reads them
        std::vector<Override> sets;
        std::istringstream lines(text.str());
        for (std::string l; std::getline(lines, l);) sets.push_back(parse_override(l));
        load_scenario_text(default_scenario_text(), "<built-in paper_3r>", sets);
      } else {
        load_scenario_text(text.str(), name);
      }
      ADD_FAILURE() << name << " loaded; the regressions are all bad input";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name.rfind("set_", 0) == 0 ? "--set" : name), std::string::npos)
          << name << ": " << e.what();
    }
  }
  EXPECT_GE(inputs, 1);
}

}  // namespace
}  // namespace mm

// mmsim-headless keys: the key reference in docs/scenario-format.md is the
// command's output, so a change to the parameter table or to the loader's
// key table (core/io/scenario_keys.hpp) that is not written into the docs
// fails here; and every key it lists is one --set accepts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "core/io/scenario_keys.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/spec/param_table.hpp"
#include "support/read_file.hpp"
#include "support/run_binary.hpp"

namespace mm {
namespace {

using test::read_file;
using test::run_binary;
using test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;

TEST(KeysCommand, TheCheckedInReferenceIsCurrent) {
  const RunResult r = run_binary(kBin, {"keys", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string path = std::string(MMSIM_SOURCE_DIR) + "/docs/scenario-format.md";
  EXPECT_EQ(r.out, read_file(path))
      << "docs/scenario-format.md is stale: run\n  build/mmsim-headless keys --markdown > "
         "docs/scenario-format.md";
}

TEST(KeysCommand, ListsEveryRowOnceAndEachIsASettableKey) {
  const RunResult r = run_binary(kBin, {"keys"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const ParamInfo& p : param_table()) {
    const std::string line = p.key() + " (";
    const std::size_t at = r.out.find(line);
    EXPECT_NE(at, std::string::npos) << p.key();
    EXPECT_EQ(r.out.find(line, at + 1), std::string::npos) << p.key() << " twice";
    const std::string value = p.type == ParamType::Flag ? "true" : "0.5";
    const RunResult set = run_binary(kBin, {"run", "--duration", "0.01", "--set", p.key() + "=" + value});
    // Accepted, or refused by a rule between keys: never as an unknown key.
    EXPECT_EQ(set.err.find("unknown key"), std::string::npos) << p.key() << ": " << set.err;
  }
}

// Every key of the loader's table has its row in the reference, under its
// section's heading, and every parameter-table row too.
TEST(KeysCommand, TheReferenceListsEveryKeyOfEverySection) {
  const RunResult r = run_binary(kBin, {"keys", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const scenario_io::KeySection& s : scenario_io::scenario_key_sections()) {
    const std::size_t at = r.out.find("\n## " + std::string(s.heading) + "\n");
    ASSERT_NE(at, std::string::npos) << s.heading;
    const std::size_t end = r.out.find("\n## ", at + 1);
    const std::string section = r.out.substr(at, end == std::string::npos ? std::string::npos : end - at);
    for (const scenario_io::ScenarioKey& k : s.keys) {
      EXPECT_NE(section.find("| `" + std::string(k.name) + "` |"), std::string::npos) << s.id << "." << k.name;
    }
  }
  for (const ParamInfo& p : param_table()) {
    EXPECT_NE(r.out.find("| `" + p.key() + "` |"), std::string::npos) << p.key();
  }
}

// The "if left out" column is what the loader gives a file without the
// key: paper_3r with that one line removed, loaded, read back.
TEST(KeysCommand, IfLeftOutIsTheLoadersValueForAFileWithoutTheKey) {
  const RunResult r = run_binary(kBin, {"keys", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string base(default_scenario_text());
  for (const ParamInfo& p : param_table()) {
    // The file without the key's line in its section.
    std::istringstream in(base);
    std::string text, section;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.front() == '[') section = line.substr(1, line.find(']') - 1);
      const bool the_key = section == p.section && line.rfind(std::string(p.name) + " ", 0) == 0;
      if (!the_key) text += line + "\n";
    }
    const Scenario s = load_scenario_text(text, "<left out>", {}, LoadFor::Check);
    double expected = 0.0;
    if (p.type == ParamType::Flag) {
      expected = s.controller.*p.controller_flag ? 1.0 : 0.0;
    } else if (p.type == ParamType::JointNumbers) {
      expected = (s.controller.*p.joint_numbers)[0];
    } else {
      expected = p.value(s.controller, s.sim);
    }
    // The row: | `key` | symbol | unit | if left out | in paper_3r | rule | meaning |
    const std::size_t at = r.out.find("| `" + p.key() + "` |");
    ASSERT_NE(at, std::string::npos) << p.key();
    const std::string row = r.out.substr(at, r.out.find('\n', at) - at);
    std::vector<std::string> cells;
    for (std::size_t from = 1, bar; (bar = row.find(" | ", from)) != std::string::npos; from = bar + 3) {
      cells.push_back(row.substr(from, bar - from));
    }
    ASSERT_GE(cells.size(), 5u) << row;
    const std::string& cell = cells[3];
    const double shown = cell == "true" ? 1.0 : cell == "false" ? 0.0 : std::strtod(cell.c_str(), nullptr);
    EXPECT_DOUBLE_EQ(shown, expected) << p.key() << ": '" << cell << "' in " << row;
  }
}

TEST(KeysCommand, RefusesAScenarioAndUnknownOptions) {
  EXPECT_EQ(run_binary(kBin, {"keys", "paper_3r"}).exit_code, 2);
  const RunResult r = run_binary(kBin, {"keys", "--markdwon"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--markdwon"), std::string::npos) << r.err;
}

TEST(KeysCommand, HelpListsEveryCommand) {
  const RunResult r = run_binary(kBin, {"--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const char* c : {"  run ", "  render ", "  sweep ", "  sweep-merge ", "  check ", "  keys ", "  results "}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
}

}  // namespace
}  // namespace mm

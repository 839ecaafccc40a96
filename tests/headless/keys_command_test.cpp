// mmsim-headless keys: the key reference in docs/parameters.md is the
// command's output, so a change to the parameter table that is not written
// into the docs fails here; and every key it lists is one --set accepts.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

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
  const std::string path = std::string(MMSIM_SOURCE_DIR) + "/docs/parameters.md";
  EXPECT_EQ(r.out, read_file(path)) << "docs/parameters.md is stale: run\n  build/mmsim-headless keys --markdown > "
                                       "docs/parameters.md";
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

TEST(KeysCommand, RefusesAScenarioAndUnknownOptions) {
  EXPECT_EQ(run_binary(kBin, {"keys", "paper_3r"}).exit_code, 2);
  const RunResult r = run_binary(kBin, {"keys", "--markdwon"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--markdwon"), std::string::npos) << r.err;
}

TEST(KeysCommand, HelpListsEveryCommand) {
  const RunResult r = run_binary(kBin, {"--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const char* c : {"  run ", "  render ", "  sweep ", "  sweep-merge ", "  keys "}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
}

}  // namespace
}  // namespace mm

// mmsim-headless results: docs/results.md is the command's output, so a
// row added to the results table (core/sim/result_fields.cpp) that is not
// written into the docs fails here.
#include <gtest/gtest.h>

#include <string>

#include "core/sim/result_fields.hpp"
#include "support/read_file.hpp"
#include "support/run_binary.hpp"

namespace mm {
namespace {

const std::string kBin = MMSIM_HEADLESS_BIN;

TEST(ResultsCommand, TheCheckedInReferenceIsCurrent) {
  const test::RunResult r = test::run_binary(kBin, {"results", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, test::read_file(std::string(MMSIM_SOURCE_DIR) + "/docs/results.md"))
      << "docs/results.md is stale: run\n  build/mmsim-headless results --markdown > docs/results.md";
}

TEST(ResultsCommand, ListsEveryFieldOfBothTables) {
  const test::RunResult r = test::run_binary(kBin, {"results"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const RobotResultField& f : robot_result_fields())
    EXPECT_NE(r.out.find("  " + std::string(f.name) + " "), std::string::npos) << f.name;
  for (const RunResultField& f : run_result_fields())
    EXPECT_NE(r.out.find("  " + std::string(f.name) + " "), std::string::npos) << f.name;
  const test::RunResult bad = test::run_binary(kBin, {"results", "paper_3r"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("results takes no scenario"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace mm

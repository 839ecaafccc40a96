// mmsim-headless --version: one line, "mmsim-headless VERSION (commit HASH)",
// exit 0. VERSION is project(mmsim VERSION ...); HASH is the source tree's
// HEAD as git reports it now, or "unknown" when the source is no git
// checkout, so a binary built before the last commit fails here (make test
// builds first). The overview lists the option.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "support/run_binary.hpp"

namespace mm {
namespace {

using test::run_binary;
using test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;

// The output of a shell command, without its trailing newline; "" when it fails.
std::string shell(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  if (pclose(p) != 0) return "";
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// What --version must name: HEAD of the source tree when it is the top of a
// git checkout (cmake/git_commit_script.cmake), else "unknown".
std::string expected_commit() {
  const std::string src = MMSIM_SOURCE_DIR;
  const std::string top = shell("git -C '" + src + "' rev-parse --show-toplevel 2>/dev/null");
  std::error_code ec;
  if (top.empty() || !std::filesystem::equivalent(top, src, ec)) return "unknown";
  const std::string head = shell("git -C '" + src + "' rev-parse --short=12 HEAD 2>/dev/null");
  return head.empty() ? "unknown" : head;
}

TEST(Version, PrintsTheProjectVersionAndTheCommitAndExitsZero) {
  const RunResult r = run_binary(kBin, {"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, std::string("mmsim-headless ") + MMSIM_VERSION + " (commit " + expected_commit() + ")\n");
}

TEST(Version, TheOverviewListsIt) {
  const RunResult r = run_binary(kBin, {"--help"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("mmsim-headless --version"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mm

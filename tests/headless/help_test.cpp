// --help on mmsim-headless and on each of its commands: the command's usage
// on stdout, exit 0, nothing run. Every option a command's usage names is
// one the command accepts, so the help cannot drift from the parsers.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/run_binary.hpp"

namespace mm {
namespace {

using test::run_binary;
using test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;
const std::vector<std::string> kCommands = {"run", "render", "sweep", "sweep-merge", "keys"};

// The usage block: from "usage:" to the first blank line.
std::string synopsis_of(const std::string& help) {
  const std::size_t begin = help.find("usage:");
  if (begin == std::string::npos) return "";
  const std::size_t end = help.find("\n\n", begin);
  return help.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

TEST(Help, EveryCommandPrintsItsOwnUsageAndExitsZero) {
  for (const std::string& c : kCommands) {
    for (const char* help : {"--help", "-h"}) {
      const RunResult r = run_binary(kBin, {c, help});
      EXPECT_EQ(r.exit_code, 0) << c << " " << help << ": " << r.err;
      EXPECT_EQ(r.err, "") << c << " " << help;
      EXPECT_EQ(r.out.rfind("usage: mmsim-headless " + c + " ", 0), 0u) << c << " " << help << ":\n" << r.out;
    }
  }
}

TEST(Help, HelpAfterOtherArgumentsStillWinsAndRunsNothing) {
  // A run with --trace would write the file; with --help nothing is run.
  const std::string trace = testing::TempDir() + "help_test_trace.csv";
  const RunResult r = run_binary(kBin, {"run", "paper_3r", "--duration", "0.1", "--trace", trace, "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("usage: mmsim-headless run ", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("converged"), std::string::npos) << r.out;
  EXPECT_NE(std::remove(trace.c_str()), 0) << "run --help wrote " << trace;
}

TEST(Help, HelpCommandIsTheCommandsHelp) {
  for (const std::string& c : kCommands) {
    const RunResult a = run_binary(kBin, {"help", c});
    const RunResult b = run_binary(kBin, {c, "--help"});
    EXPECT_EQ(a.exit_code, 0) << c;
    EXPECT_EQ(a.out, b.out) << c;
  }
  EXPECT_EQ(run_binary(kBin, {"help", "frobnicate"}).exit_code, 2);
}

TEST(Help, TheOverviewShowsEachCommandsSynopsis) {
  const RunResult all = run_binary(kBin, {"--help"});
  ASSERT_EQ(all.exit_code, 0);
  for (const std::string& c : kCommands) {
    const std::string own = synopsis_of(run_binary(kBin, {c, "--help"}).out);
    // Every option of the command's usage is in the overview too (one table).
    const std::regex option(R"(--[a-z][a-z-]*)");
    for (auto it = std::sregex_iterator(own.begin(), own.end(), option); it != std::sregex_iterator(); ++it) {
      EXPECT_NE(all.out.find(it->str()), std::string::npos) << c << ": " << it->str();
    }
  }
}

TEST(Help, EveryOptionInAUsageIsAccepted) {
  // "--name VALUE" takes a value, "--name]" is a flag.
  const std::regex option(R"(--([a-z][a-z-]*)(\]|\s+[^\s\[-]))");
  int checked = 0;
  for (const std::string& c : kCommands) {
    const std::string usage = synopsis_of(run_binary(kBin, {c, "--help"}).out);
    for (auto it = std::sregex_iterator(usage.begin(), usage.end(), option); it != std::sregex_iterator(); ++it) {
      const std::string name = "--" + (*it)[1].str();
      const bool flag = (*it)[2].str() == "]";
      // A value option as the last argument: "needs a value". A flag
      // followed by an unknown option: the unknown one is reported.
      std::vector<std::string> args = {c, name};
      if (flag) args.push_back("--zz-not-an-option");
      const RunResult r = run_binary(kBin, args);
      EXPECT_EQ(r.err.find("unknown option '" + name + "'"), std::string::npos)
          << c << " lists " << name << " but refuses it: " << r.err;
      if (flag) {
        EXPECT_NE(r.err.find("--zz-not-an-option"), std::string::npos) << c << " " << name << ": " << r.err;
        // A flag given a value is refused as such, not as unknown.
        const RunResult v = run_binary(kBin, {c, name + "=1"});
        EXPECT_EQ(v.exit_code, 2) << c << " " << name << "=1";
        EXPECT_NE(v.err.find("option '" + name + "' takes no value (given '" + name + "=1')"), std::string::npos)
            << c << " " << name << "=1: " << v.err;
      } else {
        EXPECT_NE(r.err.find("needs a value"), std::string::npos) << c << " " << name << ": " << r.err;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 20) << "the usage texts name fewer options than expected";
}

TEST(Help, NoArgumentsIsTheOverviewWithExitTwo) {
  const RunResult r = run_binary(kBin, {});
  EXPECT_EQ(r.exit_code, 2);
  for (const std::string& c : kCommands) EXPECT_NE(r.out.find("  " + c + " "), std::string::npos) << c;
}

}  // namespace
}  // namespace mm

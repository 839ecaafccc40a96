// mmsim-headless on the scenario argument: a name loads the shipped
// scenario even where a same-named file lies in the working directory, the
// summary names the file read, and a directory is refused as one (exit 2).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/run_binary.hpp"

namespace mm {
namespace {

namespace fs = std::filesystem;
using test::run_binary;
using test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;

class ScenarioArgCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("scenario_arg_cli_test." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  RunResult run_here(const std::vector<std::string>& args) { return run_binary(kBin, args, {}, dir_.string()); }

  fs::path dir_;
};

TEST_F(ScenarioArgCli, TheSummaryNamesTheShippedFileNotTheOneHere) {
  std::ofstream(dir_ / "prismatic_4") << "garbage = [\n";
  const RunResult r = run_here({"run", "prismatic_4", "--duration", "0.05"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  // "scenario         NAME (SOURCE)": the name may have spaces.
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"((^|\n)scenario +[^\n]* \(([^()\n]*)\)\n)"))) << r.out;
  const fs::path source = m[2].str();
  EXPECT_EQ(source.filename(), "prismatic_4.toml") << r.out;
  EXPECT_TRUE(fs::is_regular_file(source)) << source;
  EXPECT_TRUE(source.is_absolute()) << source;
}

TEST_F(ScenarioArgCli, ADirectoryIsSaidToBeOneWithExitTwo) {
  fs::create_directory(dir_ / "results");
  for (const std::string& arg : std::vector<std::string>{"results", (dir_ / "results").string()}) {
    for (const char* command : {"run", "render"}) {
      std::vector<std::string> args = {command, arg};
      if (std::string(command) == "render") args.insert(args.end(), {"--frames", (dir_ / "f").string()});
      const RunResult r = run_here(args);
      EXPECT_EQ(r.exit_code, 2) << command << " " << arg << ": " << r.err;
      EXPECT_NE(r.err.find("'" + arg + "' is a directory"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("cannot be read"), std::string::npos) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "f")) << "render made its frames directory for a refused scenario";
}

}  // namespace
}  // namespace mm

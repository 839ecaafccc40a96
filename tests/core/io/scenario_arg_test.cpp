// The scenario argument: a bare name is a shipped scenario before it is a
// file in the working directory, a directory is refused as one, and the
// loaded scenario's source names the file that was read.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

namespace fs = std::filesystem;

// Runs each test in a fresh empty working directory.
class ScenarioArg : public testing::Test {
 protected:
  void SetUp() override {
    old_cwd_ = fs::current_path();
    dir_ = fs::path(testing::TempDir()) / ("scenario_arg_test." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::current_path(dir_);
  }
  void TearDown() override {
    ::unsetenv("MMSIM_SCENARIO_DIR");
    fs::current_path(old_cwd_);
    fs::remove_all(dir_);
  }
  static void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

  fs::path old_cwd_, dir_;
};

// The message of the InputError f throws, or "" if it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(ScenarioArg, ABareNamePrefersTheShippedScenarioOverAFileHere) {
  // What an old Save wrote: an extensionless file named like the scenario.
  write("prismatic_4", "not = [valid toml");
  const std::string path = resolve_scenario_path("prismatic_4");
  EXPECT_EQ(fs::path(path).filename(), "prismatic_4.toml") << path;
  EXPECT_EQ(fs::path(path).parent_path().filename(), "scenarios") << path;
  const Scenario s = load_scenario_arg("prismatic_4");
  EXPECT_EQ(s.source, path);
}

TEST_F(ScenarioArg, TheDefaultsNameIsNeverShadowedEither) {
  write("paper_3r", "not = [valid toml");
  const Scenario s = load_scenario_arg("paper_3r");
  EXPECT_NE(s.source, "paper_3r");
  EXPECT_EQ(s.name, load_scenario_arg("").name);
}

TEST_F(ScenarioArg, APathStillNamesTheFileHere) {
  const std::string text(default_scenario_text());
  write("prismatic_4", text);
  EXPECT_EQ(resolve_scenario_path("./prismatic_4"), "./prismatic_4");
  EXPECT_EQ(load_scenario_arg("./prismatic_4").source, "./prismatic_4");
  write("mine.toml", text);
  EXPECT_EQ(resolve_scenario_path("mine.toml"), "mine.toml");
}

TEST_F(ScenarioArg, ABareNameThatIsNoShippedScenarioIsAFileHere) {
  write("my_run", std::string(default_scenario_text()));
  EXPECT_EQ(resolve_scenario_path("my_run"), "my_run");
  EXPECT_EQ(load_scenario_arg("my_run").source, "my_run");
}

TEST_F(ScenarioArg, ADirectoryIsRefusedAsADirectory) {
  fs::create_directory("runs");
  fs::create_directory("sub.toml");
  for (const std::string arg : {"runs", "./runs", "runs/", "sub.toml"}) {
    const std::string message = error_of([&] { resolve_scenario_path(arg); });
    EXPECT_NE(message.find("'" + arg + "' is a directory"), std::string::npos) << arg << ": " << message;
    EXPECT_EQ(message.find("cannot be read"), std::string::npos) << arg << ": " << message;
  }
  // Also when a file is loaded by path without the argument's resolution.
  const std::string message = error_of([] { load_scenario_file("runs"); });
  EXPECT_NE(message.find("'runs' is a directory"), std::string::npos) << message;
}

TEST_F(ScenarioArg, ADirectoryNamedLikeAShippedScenarioDoesNotShadowIt) {
  fs::create_directory("pr_arm");
  EXPECT_EQ(fs::path(resolve_scenario_path("pr_arm")).filename(), "pr_arm.toml");
}

TEST_F(ScenarioArg, AnUnknownNameListsTheKnownOnes) {
  const std::string message = error_of([] { resolve_scenario_path("no_such_scenario"); });
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
  EXPECT_NE(message.find("paper_3r"), std::string::npos) << message;
}

TEST_F(ScenarioArg, MmsimScenarioDirIsSearchedBeforeTheShippedScenarios) {
  const std::string text(default_scenario_text());
  fs::create_directory("mine");
  write("mine/prismatic_4.toml", text);
  write("mine/only_mine.toml", text);
  ::setenv("MMSIM_SCENARIO_DIR", (dir_ / "mine").c_str(), 1);
  EXPECT_EQ(resolve_scenario_path("prismatic_4"), (dir_ / "mine" / "prismatic_4.toml").string());
  EXPECT_EQ(load_scenario_arg("only_mine").source, (dir_ / "mine" / "only_mine.toml").string());
  // A name it does not have is still a shipped scenario.
  EXPECT_EQ(fs::path(resolve_scenario_path("pr_arm")).parent_path().filename(), "scenarios");
  const std::string message = error_of([] { resolve_scenario_path("no_such_scenario"); });
  EXPECT_NE(message.find("only_mine"), std::string::npos) << message;
  // Set but empty: as if unset.
  ::setenv("MMSIM_SCENARIO_DIR", "", 1);
  EXPECT_EQ(fs::path(resolve_scenario_path("prismatic_4")).parent_path().filename(), "scenarios");
  EXPECT_THROW(resolve_scenario_path("only_mine"), InputError);
}

}  // namespace
}  // namespace mm

// mmsim-headless check [--fix OUT.toml] (docs/scenarios.md, "Your own
// robot"): every load-time condition as a table, exit 0 when accepted and
// 2 when not; --fix writes a scenario that loads and keeps to controller
// keys and q*, or writes nothing and exits 2 when only a limit can fix it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/scenario_loader.hpp"
#include "core/spec/condition_fixes.hpp"
#include "support/read_file.hpp"
#include "support/run_binary.hpp"

namespace mm {
namespace {

using test::run_binary;
const std::string kBin = MMSIM_HEADLESS_BIN;

const std::vector<std::string> kTight = {"--set", "joints.2.min=1.05",    "--set", "joints.2.max=1.95",
                                         "--set", "controller.dtau_t=0.2"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

class CheckCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("mmsim-check-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CheckCommand, AnAcceptedScenarioExitsZeroWithEveryConditionListed) {
  const test::RunResult r = run_binary(kBin, {"check", "paper_3r"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const Scenario s = load_scenario_arg("paper_3r");
  for (const Condition& c : condition_inputs(s).evaluate()) {
    EXPECT_NE(r.out.find("\n" + std::string(c.ok ? "ok" : "warning")), std::string::npos);
    EXPECT_NE(r.out.find(" " + c.id + " "), std::string::npos) << c.id << " not in\n" << r.out;
  }
  EXPECT_NE(r.out.find("\naccepted\n"), std::string::npos) << r.out;
}

TEST_F(CheckCommand, ARefusedScenarioExitsTwoWithItsFixes) {
  const test::RunResult r = run_binary(kBin, with({"check", "paper_3r"}, kTight));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* part :
       {"ERROR    dwell_distance   joint 2 (revolute, joints.2)",
        "passes alone: controller.dtau_t <= ", "passes alone: controller.u_q_max <= ", "refused: 1 failed error(s)"}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " not in\n" << r.out;
  }
}

TEST_F(CheckCommand, FixWritesAScenarioThatLoadsWithOnlyControllerKeysChanged) {
  const std::string out = (dir_ / "fixed.toml").string();
  const test::RunResult r = run_binary(kBin, with(with({"check", "paper_3r"}, kTight), {"--fix", out}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out + ", changed:\n--set controller."), std::string::npos) << r.out;
  const Scenario fixed = load_scenario_file(out);  // every rule holds: it loads
  const Scenario before = load_scenario_arg(
      "paper_3r", {{"joints.2.min", "1.05"}, {"joints.2.max", "1.95"}, {"controller.dtau_t", "0.2"}}, LoadFor::Check);
  EXPECT_EQ(fixed.robot.joints[1].min, 1.05);  // the limits and q0 stay
  EXPECT_EQ(fixed.robot.joints[1].max, 1.95);
  EXPECT_EQ(fixed.initial.q, before.initial.q);
  const test::RunResult run = run_binary(kBin, {"run", out, "--duration", "2"});
  EXPECT_EQ(run.exit_code, 0) << run.err;  // and it runs, every guarantee kept
}

// A one-joint arm: J J^T has rank 1, so ||J^+|| is infinite at every q*
// and no value of rho' passes; only the geometry (another joint) could.
TEST_F(CheckCommand, FixWritesNothingWhenNoControllerKeyOrQStarCan) {
  const std::string file = (dir_ / "one_joint.toml").string();
  {
    std::ofstream f(file);
    f << "[platform]\nx = 0.0\ny = 0.0\ntheta = 0.0\n[[joints]]\ntype = \"revolute\"\nlength = 0.7\nq0 = 0.3\n"
         "q_star = 0.3\n[target]\nx = 1.0\ny = 1.0\n";
  }
  const std::string out = (dir_ / "none.toml").string();
  const test::RunResult r = run_binary(kBin, {"check", file, "--fix", out});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR    q_star_jpinv"), std::string::npos) << r.out;
  EXPECT_NE(
      r.err.find("no change of the controller keys or q* alone makes " + file + " pass; nothing written to " + out),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(CheckCommand, FixRefusesACooperativeScenarioAndAnUnwritablePath) {
  const test::RunResult coop = run_binary(kBin, {"check", "coop_bar", "--fix", (dir_ / "x.toml").string()});
  EXPECT_EQ(coop.exit_code, 2);
  EXPECT_NE(coop.err.find("takes a single-robot scenario"), std::string::npos) << coop.err;
  const test::RunResult bad = run_binary(kBin, {"check", "paper_3r", "--fix", (dir_ / "no" / "x.toml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("option '--fix "), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace mm

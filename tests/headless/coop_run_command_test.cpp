// `mmsim-headless run` on the cooperative scenarios, through the binary:
// the summary, the trace's per-robot column blocks, --set into [[robots]]
// entries, and each wrong cooperative set-up ending in exit 2 with a
// message that names the key and the rule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using mm::test::run_binary;

const std::string kBin = MMSIM_HEADLESS_BIN;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mmsim_coop_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST(CoopRun, SummaryJsonSaysConvergedWithEachRobot) {
  const auto r = run_binary(kBin, {"run", "coop_triangle", "--summary", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"converged\": true", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\"path_finished\": true"), std::string::npos);
  EXPECT_NE(r.out.find("\"max_grasp_stretch\": "), std::string::npos);
  // One single-robot summary per robot.
  std::size_t robots = 0;
  for (std::size_t at = r.out.find("\"max_ee_drift_mp\""); at != std::string::npos;
       at = r.out.find("\"max_ee_drift_mp\"", at + 1))
    ++robots;
  EXPECT_EQ(robots, 3u);
}

TEST(CoopRun, TraceHasTheObjectColumnsAndOneBlockPerRobot) {
  const fs::path dir = temp_dir("trace");
  const fs::path trace = dir / "bar.csv";
  const auto r =
      run_binary(kBin, {"run", "coop_bar", "--duration", "2", "--trace", trace.string(), "--trace-every", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(trace);
  std::string header;
  std::getline(in, header);
  const std::vector<std::string> cols = split(header);
  const std::vector<std::string> first = {"t",           "s",     "rate",  "obj_ref_x", "obj_ref_y",
                                          "obj_ref_phi", "obj_x", "obj_y", "obj_phi"};
  ASSERT_GE(cols.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(cols.begin(), cols.begin() + 9), first);
  // The single-robot columns after t (3 joints: 22 of them), prefixed.
  ASSERT_EQ(cols.size(), 9u + 2 * 22u) << header;
  EXPECT_EQ(cols[9], "r0.mode");
  EXPECT_EQ(cols[9 + 6], "r0.q1");
  EXPECT_EQ(cols[9 + 21], "r0.s");
  EXPECT_EQ(cols[9 + 22], "r1.mode");
  EXPECT_EQ(cols.back(), "r1.s");
  long rows = 0;
  for (std::string line; std::getline(in, line); ++rows) EXPECT_EQ(split(line).size(), cols.size());
  EXPECT_EQ(rows, 21);  // t = 0, 0.1, ..., 2
  fs::remove_all(dir);
}

TEST(CoopRun, SetReachesRobotKeys) {
  const auto base = run_binary(kBin, {"run", "coop_bar", "--summary", "json"});
  const auto changed =
      run_binary(kBin, {"run", "coop_bar", "--summary", "json", "--set", "robots.0.controller.rho_switch=3.0"});
  ASSERT_EQ(base.exit_code, 0) << base.err;
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_NE(changed.out.find("\"converged\": true"), std::string::npos);
  EXPECT_NE(base.out.substr(0, base.out.find("\"wall_s\"")), changed.out.substr(0, changed.out.find("\"wall_s\"")))
      << "robot 0's rho' should change the run";
}

struct BadSetup {
  const char* name;
  std::vector<std::string> sets;
  std::vector<std::string> expected;  // all in the message
};

class CoopRunRejects : public ::testing::TestWithParam<BadSetup> {};

TEST_P(CoopRunRejects, ExitsTwoNamingKeyAndRule) {
  const BadSetup& c = GetParam();
  const fs::path dir = temp_dir(c.name);
  const fs::path trace = dir / "t.csv";
  std::vector<std::string> args = {"run", "coop_triangle", "--trace", trace.string()};
  for (const std::string& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_binary(kBin, args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& e : c.expected)
    EXPECT_NE(r.err.find(e), std::string::npos) << "missing '" << e << "' in: " << r.err;
  EXPECT_EQ(r.err.find("internal"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(trace)) << "a failed run leaves no trace";
  EXPECT_TRUE(r.out.empty()) << r.out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Setups, CoopRunRejects,
    ::testing::Values(
        BadSetup{
            "beyond_reach", {"robots.1.grasp=[-4.0, -3.0]"}, {"key 'robots.1.grasp'", "beyond the arm's reach of 2.1"}},
        BadSetup{"ee_off_grasp",
                 {"robots.0.platform.x=-0.3"},
                 {"key 'robots.0.platform'", "must start within 0.0001 m", "from its grasp point"}},
        BadSetup{"unknown_joint_key",
                 {"robots.2.joints.2.mni=-1.0"},
                 {"unknown key 'robots.2.joints.2.mni'", "did you mean 'min'"}},
        BadSetup{"bad_joint_min", {"robots.2.joints.2.min=3.0"}, {"robots.2.joints.2.min"}},
        BadSetup{
            "condition", {"robots.1.controller.rho_switch=6"}, {"key 'robots.1.controller.rho_switch'", "rho' < rho"}},
        // The key the user set, not the rule's own (reported_key).
        BadSetup{"condition_names_the_set_key",
                 {"robots.0.controller.eps_m=0.2"},
                 {"key 'robots.0.controller.eps_m'", "eps^m < eps^m'"}},
        BadSetup{"shared_sim_key_named", {"sim.dt=0.2"}, {"key 'sim.dt'", "dtau^t >= dt"}},
        BadSetup{"unknown_robot_key", {"robots.0.target.x=1"}, {"unknown key 'robots.0.target'", "a [[robots]] entry"}},
        BadSetup{"too_fast", {"object_path.speed=2.0"}, {"key 'object_path.speed'", "robots.0.controller.v_e_max"}},
        BadSetup{"repeated_pose",
                 {"object_path.poses=[[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]"},
                 {"key 'object_path.poses.1'", "consecutive poses must differ"}},
        BadSetup{"one_robot", {"robots=[]"}, {"key 'robots'", "2 to 8"}},
        BadSetup{"bad_object", {"object.mass=-1"}, {"key 'object.mass' = -1", "must be > 0"}}),
    [](const ::testing::TestParamInfo<BadSetup>& info) { return std::string(info.param.name); });

// coop_bar with robot 0's q2 held to 1.5 +- 0.3 rad, which an earlier
// interval budget refused: it runs, and each robot's e-m cycles are counted.
TEST(CoopRun, ARobotWithTightLimitsRuns) {
  const auto r = run_binary(kBin, {"run", "coop_bar", "--summary", "json", "--duration", "20", "--set",
                                   "robots.0.joints.2.min=1.2", "--set", "robots.0.joints.2.max=1.8"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::size_t robots = r.out.find("\"robots\": [");
  ASSERT_NE(robots, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"cycles\": ", robots), std::string::npos) << r.out;
}

TEST(CoopRun, FileErrorsNameTheLineOfTheRobotEntry) {
  const fs::path dir = temp_dir("file");
  const fs::path file = dir / "bad.toml";
  std::ifstream src(std::string(MMSIM_SOURCE_DIR) + "/assets/scenarios/coop_bar.toml");
  std::stringstream text;
  text << src.rdbuf();
  std::string body = text.str();
  const std::string from = "[robots.controller]\nv_e_max = 1.2\n\n[sim]";
  ASSERT_NE(body.find(from), std::string::npos);
  body.replace(body.find(from), from.size(), "[robots.controller]\nv_e_max = 1.2\nk_ee = 2.0\n\n[sim]");
  std::ofstream(file) << body;
  const auto r = run_binary(kBin, {"run", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown key 'robots.1.controller.k_ee'"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace

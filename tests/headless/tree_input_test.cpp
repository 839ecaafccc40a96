// `mmsim-headless run` on trees: the trace of the dual arm carries the
// midpoint of its hands as the EE, and every broken tree (a cycle, a parent
// that does not exist or comes later, an operational point that names no
// tip) ends with exit 2 and a message naming the joint and the rule.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using mm::test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;
const std::string kDualArm = std::string(MMSIM_SOURCE_DIR) + "/assets/scenarios/dual_arm.toml";

std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  std::string cmd = "mmsim-headless";
  for (const std::string& a : args) cmd += " " + a;
  return cmd + "\nexit " + std::to_string(r.exit_code) + "\nstderr: " + r.err;
}

std::vector<double> split_numbers(const std::string& line) {
  std::vector<double> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(std::strtod(cell.c_str(), nullptr));
  return out;
}

// The hands of the dual arm from a trace row, by its own kinematics: torso
// (joint 1) then each two-joint arm, angles summed from the heading.
TEST(TreeRun, TraceEeIsTheMidpointOfTheHands) {
  const fs::path dir = fs::temp_directory_path() / ("mm_tree_run_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string trace = (dir / "dual.csv").string();
  const std::vector<std::string> args = {"run", "dual_arm", "--trace", trace, "--trace-every", "500"};
  const RunResult r = mm::test::run_binary(kBin, args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  std::ifstream in(trace);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,mode,from,to,x,y,theta,q1,q2,q3,q4,q5,ee_x,ee_y,ref_x,ref_y,u_v,u_w,u_q1,u_q2,u_q3,u_q4,"
            "u_q5,jpinv,d_feas,align,s");
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<double> v = split_numbers(line);
    const double x = v[4], y = v[5], th = v[6];
    const double q1 = v[7], q2 = v[8], q3 = v[9], q4 = v[10], q5 = v[11];
    auto u = [](double a) { return std::array<double, 2>{std::cos(a), std::sin(a)}; };
    // Lengths of dual_arm.toml: torso 0.2, upper arms 0.6, forearms 0.5.
    const double sx = x + 0.2 * u(th + q1)[0], sy = y + 0.2 * u(th + q1)[1];
    const double lx = sx + 0.6 * u(th + q1 + q2)[0] + 0.5 * u(th + q1 + q2 + q3)[0];
    const double ly = sy + 0.6 * u(th + q1 + q2)[1] + 0.5 * u(th + q1 + q2 + q3)[1];
    const double rx = sx + 0.6 * u(th + q1 + q4)[0] + 0.5 * u(th + q1 + q4 + q5)[0];
    const double ry = sy + 0.6 * u(th + q1 + q4)[1] + 0.5 * u(th + q1 + q4 + q5)[1];
    // The trace prints 10 significant digits.
    EXPECT_NEAR(v[12], 0.5 * (lx + rx), 1e-8) << line;
    EXPECT_NEAR(v[13], 0.5 * (ly + ry), 1e-8) << line;
    ++rows;
  }
  EXPECT_GT(rows, 50);
  fs::remove_all(dir);
}

struct BadTree {
  std::string name;
  std::vector<std::string> sets;      // --set arguments on dual_arm
  std::vector<std::string> expected;  // substrings of stderr
};

void PrintTo(const BadTree& c, std::ostream* os) { *os << c.name; }

class BadTreeTest : public ::testing::TestWithParam<BadTree> {};

TEST_P(BadTreeTest, ExitsWithCode2AndNamesTheJoint) {
  const BadTree& c = GetParam();
  std::vector<std::string> args = {"run", "dual_arm"};
  for (const std::string& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const RunResult r = mm::test::run_binary(kBin, args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_EQ(r.out, "") << describe(args, r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << describe(args, r);
  for (const std::string& e : c.expected) {
    EXPECT_NE(r.err.find(e), std::string::npos) << "stderr lacks '" << e << "'\n" << describe(args, r);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Trees, BadTreeTest,
    ::testing::Values(
        BadTree{
            "cycle", {"joints.2.parent=3", "joints.3.parent=2"}, {"joints.2.parent", "joint 2", "cycle (2 -> 3 -> 2)"}},
        BadTree{"own_parent", {"joints.3.parent=3"}, {"joints.3.parent", "joint 3", "cycle (3 -> 3)"}},
        BadTree{
            "missing_parent", {"joints.4.parent=9"}, {"joints.4.parent", "= 9", "joint 4: parent 9 does not exist"}},
        BadTree{"parent_zero", {"joints.4.parent=0"}, {"joints.4.parent", "joint 4: parent 0 does not exist"}},
        BadTree{"parent_listed_later",
                {"joints.2.parent=4"},
                {"joints.2.parent", "joint 2: parent 4 must be listed before it"}},
        BadTree{"parent_on_root", {"joints.1.parent=2"}, {"joints.1.parent", "joint 1 is the root"}},
        BadTree{"parent_not_an_integer", {"joints.4.parent=1.5"}, {"joints.4.parent", "1.5", "integer"}},
        BadTree{"tip_with_children",
                {"ee.tips=[2, 5]"},
                {"ee.tips.0", "= 2", "joint 2 is no tip: joint 3 sits on its link", "the tips are joints 3, 5"}},
        BadTree{"tip_out_of_range", {"ee.tips=[3, 7]"}, {"ee.tips.1", "joint 7 does not exist"}},
        BadTree{"tip_zero", {"ee.tips=[0]"}, {"ee.tips.0", "joint 0 does not exist"}},
        BadTree{"no_tips", {"ee.tips=[]"}, {"ee.tips", "names no tip"}},
        BadTree{"tip_twice", {"ee.tips=[3, 3]"}, {"ee.tips.1", "joint 3 is listed twice"}},
        BadTree{"tip_not_an_integer", {"ee.tips=[3.0]"}, {"ee.tips.0", "integer"}},
        BadTree{"unknown_ee_key", {"ee.tip=[3]"}, {"ee.tip", "did you mean", "'tips'"}}),
    [](const ::testing::TestParamInfo<BadTree>& info) { return info.param.name; });

// In a file, the message names the file and the line of the bad parent.
TEST(BadTreeFile, NamesTheFileAndLine) {
  std::ifstream in(kDualArm);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::string from = "parent = 1\n";
  const std::size_t at = toml.find(from);
  ASSERT_NE(at, std::string::npos);
  toml.replace(at, from.size(), "parent = 6\n");
  const int line = 1 + static_cast<int>(std::count(toml.begin(), toml.begin() + static_cast<long>(at), '\n'));
  const fs::path file = fs::temp_directory_path() / ("mm_bad_tree_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << toml;
  const std::vector<std::string> args = {"run", file.string()};
  const RunResult r = mm::test::run_binary(kBin, args);
  fs::remove(file);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_NE(r.err.find(file.string() + ":" + std::to_string(line)), std::string::npos) << describe(args, r);
  EXPECT_NE(r.err.find("joints.4.parent"), std::string::npos) << describe(args, r);
  EXPECT_NE(r.err.find("joint 4: parent 6 does not exist"), std::string::npos) << describe(args, r);
}

}  // namespace

// Every scenario under assets/scenarios/ is loaded, validated and run to
// convergence by mmsim-headless, and renders a first frame that shows the
// robot. The directory is listed when this program runs, so a scenario
// added later is picked up without a change here; each scenario is its own
// test, named after it (tests/CMakeLists.txt gives each its ctest entry).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "render/png_read.hpp"
#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kBin = MMSIM_HEADLESS_BIN;

std::vector<fs::path> scenario_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(MMSIM_SOURCE_DIR) / "assets" / "scenarios")) {
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// gtest names: letters, digits and '_' only, not starting with a digit (as
// CMake's MAKE_C_IDENTIFIER, which names the ctest tests the same way).
std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) name.insert(0, "_");
  return name;
}

std::string describe(const std::vector<std::string>& args, const mm::test::RunResult& r) {
  std::string cmd = "mmsim-headless";
  for (const std::string& a : args) cmd += " " + a;
  return cmd + "\nexit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

class EveryScenario : public ::testing::TestWithParam<fs::path> {
 protected:
  EveryScenario() {
    tmp_ = fs::temp_directory_path() /
           ("every_scenario_test." + std::to_string(::getpid()) + "." + GetParam().stem().string());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  ~EveryScenario() override { fs::remove_all(tmp_); }
  fs::path tmp_;
};

TEST_P(EveryScenario, RunsToConvergenceWithinItsDuration) {
  const std::vector<std::string> args = {"run", GetParam().string(), "--summary", "json"};
  const mm::test::RunResult r = mm::test::run_binary(kBin, args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_NE(r.out.find("\"converged\": true"), std::string::npos) << describe(args, r);
  // Converged means ending in e at the reference: the final error is small.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\"final_error\": ([-+0-9.eE]+)"))) << r.out;
  EXPECT_LE(std::stod(m[1].str()), 0.01) << describe(args, r);
}

// Pixels within a few levels of colour (r, g, b) in every channel.
long count_colour(const mm::test::Image& img, int r, int g, int b) {
  long n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    if (std::abs(img.rgba[i] - r) <= 8 && std::abs(img.rgba[i + 1] - g) <= 8 && std::abs(img.rgba[i + 2] - b) <= 8) {
      ++n;
    }
  }
  return n;
}

TEST_P(EveryScenario, FirstRenderedFrameShowsTheRobot) {
  const fs::path dir = tmp_ / "frames";
  const std::vector<std::string> args = {
      "render", GetParam().string(), "--frames", dir.string(), "--duration", "0.01", "--size", "960x600"};
  const mm::test::RunResult r = mm::test::run_binary(kBin, args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  const mm::test::Image img = mm::test::read_png((dir / "frame_000000.png").string());
  ASSERT_TRUE(img.error.empty()) << img.error;
  ASSERT_EQ(img.width, 960);
  ASSERT_EQ(img.height, 600);
  // Not one flat colour: a good share of the pixels differ from the corner's.
  const std::uint8_t* bg = img.at(img.width - 1, img.height - 1);
  long ink = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    ink += std::abs(img.rgba[i] - bg[0]) + std::abs(img.rgba[i + 1] - bg[1]) + std::abs(img.rgba[i + 2] - bg[2]) > 60
               ? 1
               : 0;
  }
  EXPECT_GT(ink, 4000) << "the frame looks blank";
  // The robot is in view: its chassis grey (#8C96A0, drawn only for the
  // platform) covers a patch of pixels. (At this size the overlay leaves it
  // uncovered; at 480x300 it can sit under the overlay's translucent panel.)
  EXPECT_GT(count_colour(img, 0x8C, 0x96, 0xA0), 200) << "no chassis in the first frame";
}

INSTANTIATE_TEST_SUITE_P(AssetScenarios, EveryScenario, ::testing::ValuesIn(scenario_files()), test_name);

// The listing itself: at least the scenarios shipped with this test.
TEST(EveryScenarioListing, FindsTheShippedScenarios) {
  std::vector<std::string> stems;
  for (const fs::path& p : scenario_files()) stems.push_back(p.stem().string());
  for (const char* name : {"paper_3r", "prismatic_4", "props_walls", "path_circle", "path_figure8", "obstacle_push"}) {
    EXPECT_NE(std::find(stems.begin(), stems.end(), name), stems.end()) << name;
  }
}

}  // namespace

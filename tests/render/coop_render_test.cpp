// `mmsim-headless render` on a cooperative scenario, end to end: frames and
// frames.json as for one robot, the object drawn where the camera projects
// it, the robots' links in the colour of their own modes, and the options
// that show one robot's controller refused with exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "png_read.hpp"
#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using mm::test::run_binary;

const std::string kBin = MMSIM_HEADLESS_BIN;

class CoopRender : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fs::temp_directory_path() / ("mmsim_coop_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override { fs::remove_all(tmp_); }
  fs::path tmp_;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Counts pixels within 40 (sum of RGB differences) of colour c in a
// radius-r square about (x, y).
int count_near(const mm::test::Image& img, int x, int y, int r, int cr, int cg, int cb) {
  int n = 0;
  for (int j = std::max(0, y - r); j <= std::min(img.height - 1, y + r); ++j)
    for (int i = std::max(0, x - r); i <= std::min(img.width - 1, x + r); ++i) {
      const std::uint8_t* p = img.at(i, j);
      n += std::abs(p[0] - cr) + std::abs(p[1] - cg) + std::abs(p[2] - cb) < 40 ? 1 : 0;
    }
  return n;
}

// The same over the rectangle [x0, x1) x [y0, y1): the overlay and the
// legend (top left, down to about 200 px) have the mode colours too.
int count_in(const mm::test::Image& img, int x0, int y0, int x1, int y1, int cr, int cg, int cb) {
  int n = 0;
  for (int j = y0; j < std::min(y1, img.height); ++j)
    for (int i = x0; i < std::min(x1, img.width); ++i) {
      const std::uint8_t* p = img.at(i, j);
      n += std::abs(p[0] - cr) + std::abs(p[1] - cg) + std::abs(p[2] - cb) < 40 ? 1 : 0;
    }
  return n;
}
// Outside the legend: the rows below it, and the columns right of it.
int count_clear(const mm::test::Image& img, int cr, int cg, int cb) {
  return count_in(img, 0, 210, 300, img.height, cr, cg, cb) + count_in(img, 300, 0, img.width, img.height, cr, cg, cb);
}

TEST_F(CoopRender, FramesShowTheObjectWhereTheCameraPutsIt) {
  const fs::path dir = tmp_ / "frames";
  const auto r = run_binary(
      kBin, {"render", "coop_bar", "--frames", dir.string(), "--duration", "1", "--fps", "10", "--size", "640x360"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = read_text(dir / "frames.json");
  EXPECT_NE(manifest.find("\"count\": 11"), std::string::npos) << manifest;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      manifest, m, std::regex(R"re("center": \[([-0-9.e]+), ([-0-9.e]+)\], "pixels_per_meter": ([0-9.e]+))re")));
  const double cx = std::stod(m[1]), cy = std::stod(m[2]), ppm = std::stod(m[3]);
  for (int k : {0, 10}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    const mm::test::Image img = mm::test::read_png((dir / name).string());
    ASSERT_TRUE(img.error.empty()) << img.error;
    ASSERT_EQ(img.width, 640);
    // The bar's centre is at the path's first pose (0, 0) at t = 0, and
    // still within a few cm of it at t = 1 s (the path starts at rest).
    const int px = static_cast<int>(std::lround(0.5 * 640 + (0.0 - cx) * ppm));
    const int py = static_cast<int>(std::lround(0.5 * 360 - (0.0 - cy) * ppm));
    // The object's fill, 0x8B5A2B.
    EXPECT_GT(count_near(img, px, py, 3, 0x8B, 0x5A, 0x2B), 5)
        << name << " has no object at (" << px << ", " << py << ")";
  }
  // Links in e are the e colour 0x0072B2 (both robots start in e).
  const mm::test::Image first = mm::test::read_png((dir / "frame_000000.png").string());
  EXPECT_GT(count_clear(first, 0x00, 0x72, 0xB2), 300);
  EXPECT_EQ(count_clear(first, 0xE6, 0x9F, 0x00), 0) << "a link in the m colour at t = 0";
}

// A polygon object is filled in one colour: no overlapping translucent
// strokes that show as streaks. coop_triangle's centroid is the origin
// of its frame, on the path's first pose (0, 0) at t = 0; a 15 x 15 px
// square there lies well inside the triangle, away from its edges and
// the robots' links.
TEST_F(CoopRender, APolygonObjectIsFilledEvenly) {
  const fs::path dir = tmp_ / "frames";
  const auto r = run_binary(kBin, {"render", "coop_triangle", "--frames", dir.string(), "--duration", "0.1", "--fps",
                                   "10", "--size", "1280x720"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = read_text(dir / "frames.json");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      manifest, m, std::regex(R"re("center": \[([-0-9.e]+), ([-0-9.e]+)\], "pixels_per_meter": ([0-9.e]+))re")));
  const double cx = std::stod(m[1]), cy = std::stod(m[2]), ppm = std::stod(m[3]);
  const mm::test::Image img = mm::test::read_png((dir / "frame_000000.png").string());
  ASSERT_TRUE(img.error.empty()) << img.error;
  const int px = static_cast<int>(std::lround(0.5 * 1280 - cx * ppm));
  const int py = static_cast<int>(std::lround(0.5 * 720 + cy * ppm));
  int worst = 0;
  for (int j = py - 7; j <= py + 7; ++j)
    for (int i = px - 7; i <= px + 7; ++i) {
      const std::uint8_t* p = img.at(i, j);
      worst = std::max({worst, std::abs(p[0] - 0x8B), std::abs(p[1] - 0x5A), std::abs(p[2] - 0x2B)});
    }
  EXPECT_LE(worst, 2) << "the fill at (" << px << ", " << py << ") is not 0x8B5A2B throughout";
}

TEST_F(CoopRender, ARobotInMIsDrawnInTheMColour) {
  const fs::path dir = tmp_ / "frames";
  // coop_bar: robot 0 is in m from about 6.5 s to 9.7 s (its trace says so).
  const auto r = run_binary(
      kBin, {"render", "coop_bar", "--frames", dir.string(), "--duration", "8", "--fps", "1", "--size", "640x360"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = read_text(dir / "frames.json");
  EXPECT_NE(manifest.find("\"index\": 8, \"t\": 8, \"step\": 8000, \"mode\": \"m\""), std::string::npos) << manifest;
  const mm::test::Image img = mm::test::read_png((dir / "frame_000008.png").string());
  ASSERT_TRUE(img.error.empty()) << img.error;
  EXPECT_GT(count_clear(img, 0xE6, 0x9F, 0x00), 300) << "no link in the m colour";
  EXPECT_GT(count_clear(img, 0x00, 0x72, 0xB2), 50) << "no link in the e colour";
}

// --plot has one block of panels per robot (mode, ||J+||, d(q, F^c),
// |align|): taller than one robot's chart, with a mode line in e's colour
// in each half.
TEST_F(CoopRender, PlotHasABlockPerRobot) {
  const fs::path one = tmp_ / "one.png", two = tmp_ / "two.png";
  for (const auto& [scenario, plot] : {std::pair{"paper_3r", one}, std::pair{"coop_bar", two}}) {
    const auto r = run_binary(kBin, {"render", scenario, "--frames", (tmp_ / scenario).string(), "--duration", "8",
                                     "--fps", "1", "--size", "160x100", "--plot", plot.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const mm::test::Image a = mm::test::read_png(one.string()), b = mm::test::read_png(two.string());
  ASSERT_TRUE(a.error.empty() && b.error.empty()) << a.error << b.error;
  EXPECT_EQ(b.width, a.width);
  EXPECT_GT(b.height, 2 * a.height - 200) << "one block per robot";
  // Robot 1 of coop_bar stays in e over the first 8 s: its block, the
  // lower half, has a long e line of its own.
  EXPECT_GT(count_in(b, 0, 0, b.width, b.height / 2, 0x00, 0x72, 0xB2), 400);
  EXPECT_GT(count_in(b, 0, b.height / 2, b.width, b.height, 0x00, 0x72, 0xB2), 400);
  // The red threshold lines of robot 1's block: rho, rho', eps^e, eps^e',
  // eps^m, eps^m' (scene/switching_plots.hpp), as in render_command_test.
  EXPECT_GT(count_in(b, 0, b.height / 2, b.width, b.height, 0xD6, 0x27, 0x28), 5 * 500);
}

// The section headers of --panel (Dear ImGui's light style: 0xBAD4F3 over
// the window) crossed by a vertical line through the panel, right of every
// header's text: one run of rows each. A header cut off by the frame's
// bottom edge counts only if at least 10 rows of it show.
int header_bands(const mm::test::Image& img, int x) {
  int bands = 0, run = 0;
  for (int y = 0; y <= img.height; ++y) {
    const std::uint8_t* p = y < img.height ? img.at(x, y) : nullptr;
    const bool header = p && std::abs(p[0] - 0xBA) <= 3 && std::abs(p[1] - 0xD4) <= 3 && std::abs(p[2] - 0xF3) <= 3;
    if (header) {
      ++run;
    } else {
      bands += run >= 10 ? 1 : 0;
      run = 0;
    }
  }
  return bands;
}

// At the default 1280x720 every section of the panel shows, the last
// (Scenario and recording) too: 7 for one robot, 9 with Robots and Object.
TEST_F(CoopRender, EveryPanelSectionFitsA720PixelFrame) {
  for (const auto& [scenario, sections] : {std::pair{"paper_3r", 7}, std::pair{"coop_bar", 9}}) {
    const fs::path dir = tmp_ / scenario;
    const auto r = run_binary(kBin, {"render", scenario, "--frames", dir.string(), "--duration", "8", "--fps", "1",
                                     "--panel", "--print-item", "section.Plots", "--print-item", "panel.end"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const mm::test::Image img = mm::test::read_png((dir / "frame_000008.png").string());
    ASSERT_TRUE(img.error.empty()) << img.error;
    EXPECT_EQ(header_bands(img, 1260), sections) << scenario;
    // The panel says where the last section's header and its content's end
    // are: both inside the 720 px frame, so nothing needs scrolling.
    for (const char* key : {"section.Plots", "panel.end"}) {
      const std::string tag = std::string("mmsim-headless: item ") + key + " at ";
      const std::size_t at = r.out.find(tag);
      ASSERT_NE(at, std::string::npos) << key << " not printed: " << r.out;
      float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      ASSERT_EQ(std::sscanf(r.out.c_str() + at + tag.size(), "%f %f %f %f", &x0, &y0, &x1, &y1), 4) << r.out;
      EXPECT_GT(y0, 100.0f) << scenario << " " << key;
      EXPECT_LE(y1, 720.0f) << scenario << " " << key;
      EXPECT_GE(x0, 1280.0f - 440.0f) << scenario << " " << key;  // in the panel (ui::panel_width_for(1280))
    }
  }
}

// --panel on a cooperative run: the same panel, with a row per robot under
// Robots. At t = 8 s robot 0 is in m and robot 1 in e: both badges show,
// in the mode table's colours, in the panel's part of the frame.
TEST_F(CoopRender, PanelShowsEveryRobotsMode) {
  const fs::path dir = tmp_ / "frames";
  const auto r = run_binary(kBin, {"render", "coop_bar", "--frames", dir.string(), "--duration", "8", "--fps", "1",
                                   "--size", "1280x720", "--panel"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const mm::test::Image img = mm::test::read_png((dir / "frame_000008.png").string());
  ASSERT_TRUE(img.error.empty()) << img.error;
  const int panel_x = 1280 - 440;  // ui::panel_width_for(1280)
  EXPECT_GT(count_in(img, panel_x, 0, img.width, 250, 0xE6, 0x9F, 0x00), 200) << "no m badge in the panel";
  EXPECT_GT(count_in(img, panel_x, 120, img.width, 250, 0x00, 0x72, 0xB2), 200) << "no e badge under Robots";
}

}  // namespace

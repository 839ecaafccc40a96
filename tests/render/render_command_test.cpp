// End-to-end tests of `mmsim-headless render`: the binary runs as a child
// process; its frames are read back with libpng and its frames.json with a
// few regular expressions (the file's layout is fixed by frames_manifest).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "png_read.hpp"
#include "support/read_file.hpp"
#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using mm::test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;

std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  std::string cmd = "mmsim-headless";
  for (const std::string& a : args) cmd += " " + a;
  return cmd + "\nexit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Frame {
  long index = 0, step = 0;
  double t = 0;
  std::string mode, file;
};

struct Manifest {
  double fps = 0, ppm = 0, cx = 0, cy = 0, dt = 0;
  int width = 0, height = 0;
  long count = -1;
  std::string name, source;
  std::vector<Frame> frames;
};

double number_after(const std::string& text, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  if (!std::regex_search(text, m, re)) {
    ADD_FAILURE() << "no " << key << " in frames.json";
    return NAN;
  }
  return std::stod(m[1].str());
}

Manifest read_manifest(const fs::path& path) {
  const std::string text = mm::test::read_file(path);
  Manifest m;
  m.fps = number_after(text, "fps");
  m.count = static_cast<long>(number_after(text, "count"));
  m.dt = number_after(text, "dt");
  m.ppm = number_after(text, "pixels_per_meter");
  std::smatch s;
  if (std::regex_search(text, s, std::regex("\"size\": \\[(\\d+), (\\d+)\\]"))) {
    m.width = std::stoi(s[1].str());
    m.height = std::stoi(s[2].str());
  }
  if (std::regex_search(text, s, std::regex("\"center\": \\[([-+0-9.eE]+), ([-+0-9.eE]+)\\]"))) {
    m.cx = std::stod(s[1].str());
    m.cy = std::stod(s[2].str());
  }
  if (std::regex_search(text, s, std::regex("\"name\": \"([^\"]*)\", \"source\": \"([^\"]*)\""))) {
    m.name = s[1].str();
    m.source = s[2].str();
  }
  const std::regex frame_re(
      "\\{\"index\": (\\d+), \"t\": ([-+0-9.eE]+), \"step\": (\\d+), \"mode\": \"(.)\", "
      "\"file\": \"([^\"]+)\"\\}");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), frame_re); it != std::sregex_iterator(); ++it) {
    m.frames.push_back({std::stol((*it)[1].str()), std::stol((*it)[3].str()), std::stod((*it)[2].str()), (*it)[4].str(),
                        (*it)[5].str()});
  }
  return m;
}

class RenderCommandTest : public ::testing::Test {
 protected:
  RenderCommandTest() {
    tmp_ = fs::temp_directory_path() / ("render_command_test." + std::to_string(::getpid()) + "." +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  ~RenderCommandTest() override { fs::remove_all(tmp_); }

  RunResult render(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    std::vector<std::string> all = {"render"};
    all.insert(all.end(), args.begin(), args.end());
    last_args_ = all;
    return mm::test::run_binary(kBin, all, env);
  }
  std::string last() const { return last_args_.empty() ? "" : last_args_.back(); }

  fs::path tmp_;
  std::vector<std::string> last_args_;
};

#define EXPECT_RUN(result, code) ASSERT_EQ((result).exit_code, code) << describe(last_args_, result)

// Every shipped scenario renders, and its first frame is not blank.
TEST_F(RenderCommandTest, EveryShippedScenarioRendersAFirstFrame) {
  int scenarios = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(MMSIM_SOURCE_DIR) / "assets" / "scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    ++scenarios;
    const fs::path dir = tmp_ / entry.path().stem();
    EXPECT_RUN(render({entry.path().string(), "--frames", dir.string(), "--duration", "0.01", "--size", "320x200"}), 0);
    const mm::test::Image img = mm::test::read_png((dir / "frame_000000.png").string());
    ASSERT_TRUE(img.error.empty()) << entry.path() << ": " << img.error;
    // Not one flat colour: count pixels away from the background.
    const std::uint8_t* bg = img.at(img.width - 1, img.height / 2);
    long ink = 0;
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
      ink += std::abs(img.rgba[i] - bg[0]) + std::abs(img.rgba[i + 1] - bg[1]) > 60 ? 1 : 0;
    }
    EXPECT_GT(ink, 500) << entry.path() << " looks blank";
  }
  EXPECT_GE(scenarios, 3);
}

TEST_F(RenderCommandTest, DefaultSizeFramesAreValidPngsWithAManifest) {
  const fs::path dir = tmp_ / "frames";  // created by the command
  const RunResult r = render({"--frames", dir.string(), "--duration", "0.2"});
  EXPECT_RUN(r, 0);
  const Manifest m = read_manifest(dir / "frames.json");
  ASSERT_EQ(m.count, 7);  // t = 0, 1/30, ..., 6/30 = 0.2
  ASSERT_EQ(m.frames.size(), 7u);
  EXPECT_EQ(m.width, 1280);
  EXPECT_EQ(m.height, 720);
  for (const Frame& f : m.frames) {
    const mm::test::Image img = mm::test::read_png((dir / f.file).string());
    ASSERT_TRUE(img.error.empty()) << f.file << ": " << img.error;
    EXPECT_EQ(img.width, 1280) << f.file;
    EXPECT_EQ(img.height, 720) << f.file;
  }
  // The frames, the manifest and nothing else (no temporaries).
  std::vector<std::string> expected = {"frames.json"};
  for (int k = 0; k < 7; ++k) expected.push_back("frame_00000" + std::to_string(k) + ".png");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(files_in(dir), expected);
  EXPECT_NE(r.out.find("frames written   7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ms per frame"), std::string::npos) << r.out;
}

TEST_F(RenderCommandTest, FramesHaveTheRequestedSize) {
  const fs::path dir = tmp_ / "small";
  EXPECT_RUN(render({"--frames", dir.string(), "--size", "320x200", "--duration", "0.1"}), 0);
  const Manifest m = read_manifest(dir / "frames.json");
  ASSERT_EQ(m.frames.size(), 4u);
  EXPECT_EQ(m.width, 320);
  EXPECT_EQ(m.height, 200);
  for (const Frame& f : m.frames) {
    const mm::test::Image img = mm::test::read_png((dir / f.file).string());
    ASSERT_TRUE(img.error.empty()) << img.error;
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 200);
  }
}

TEST_F(RenderCommandTest, ManifestTimesStepsAndModesMatchTheFrameRate) {
  const fs::path dir = tmp_ / "f";
  EXPECT_RUN(render({"--frames", dir.string(), "--fps", "10", "--duration", "3", "--size", "160x100"}), 0);
  const Manifest m = read_manifest(dir / "frames.json");
  EXPECT_EQ(m.fps, 10.0);
  EXPECT_EQ(m.dt, 0.001);
  EXPECT_EQ(m.source, "<built-in paper_3r>");
  ASSERT_EQ(m.count, 31);
  ASSERT_EQ(m.frames.size(), 31u);
  std::string modes;
  for (size_t k = 0; k < m.frames.size(); ++k) {
    const Frame& f = m.frames[k];
    EXPECT_EQ(f.index, static_cast<long>(k));
    EXPECT_NEAR(f.t, static_cast<double>(k) / 10.0, 1e-12);
    EXPECT_EQ(f.step, static_cast<long>(k) * 100);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", k);
    EXPECT_EQ(f.file, name);
    EXPECT_TRUE(f.mode == "e" || f.mode == "m" || f.mode == "p" || f.mode == "t") << f.mode;
    modes += f.mode;
  }
  EXPECT_EQ(modes.front(), 'e');  // the paper example starts in e
}

TEST_F(RenderCommandTest, InexactFrameTimesTakeTheNearestStepAndSaySo) {
  const fs::path dir = tmp_ / "f";
  const RunResult r = render({"--frames", dir.string(), "--fps", "30", "--duration", "0.1", "--size", "160x100"});
  EXPECT_RUN(r, 0);
  EXPECT_NE(r.err.find("nearest step"), std::string::npos) << r.err;
  const Manifest m = read_manifest(dir / "frames.json");
  ASSERT_EQ(m.frames.size(), 4u);
  const long expected_steps[] = {0, 33, 67, 100};  // round(k * 1000 / 30)
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(m.frames[k].step, expected_steps[k]);
}

TEST_F(RenderCommandTest, TargetCrosshairIsAtItsProjectedPixel) {
  const fs::path dir = tmp_ / "f";
  EXPECT_RUN(
      render({"--frames", dir.string(), "--duration", "0.01", "--set", "target.x=0.5", "--set", "target.y=-0.25"}), 0);
  const Manifest m = read_manifest(dir / "frames.json");
  ASSERT_EQ(m.frames.size(), 1u);
  ASSERT_GT(m.ppm, 0);
  const mm::test::Image img = mm::test::read_png((dir / m.frames[0].file).string());
  ASSERT_TRUE(img.error.empty()) << img.error;

  // scene/camera.hpp, pixels from the top-left, y down.
  const auto project = [&](double x, double y) {
    return std::pair<double, double>{0.5 * m.width + (x - m.cx) * m.ppm, 0.5 * m.height - (y - m.cy) * m.ppm};
  };
  // palette::target, 0xD62728.
  const int target[3] = {0xD6, 0x27, 0x28};
  const auto distance = [&](int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(p[c] - target[c]));
    return d;
  };
  const auto [tx, ty] = project(0.5, -0.25);
  const int x0 = static_cast<int>(std::floor(tx)), y0 = static_cast<int>(std::floor(ty));
  ASSERT_TRUE(x0 > 0 && y0 > 0 && x0 < img.width - 1 && y0 < img.height - 1) << tx << ", " << ty;
  int best = 255;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) best = std::min(best, distance(x0 + dx, y0 + dy));
  }
  EXPECT_LE(best, 12) << "no crosshair colour around pixel (" << x0 << ", " << y0 << ")";
  // Off the bars and the ring, 0.14 m away on the diagonal: not crosshair red.
  const auto [ox, oy] = project(0.5 + 0.1, -0.25 + 0.1);
  EXPECT_GT(distance(static_cast<int>(ox), static_cast<int>(oy)), 60);
}

TEST_F(RenderCommandTest, TwoRendersAreByteIdentical) {
  const fs::path a = tmp_ / "a", b = tmp_ / "b";
  for (const fs::path& d : {a, b}) {
    EXPECT_RUN(render({"--frames", d.string(), "--size", "320x200", "--duration", "0.5"}), 0);
  }
  const std::vector<std::string> names = files_in(a);
  ASSERT_EQ(names, files_in(b));
  ASSERT_EQ(names.size(), 17u);  // 16 frames and the manifest
  for (const std::string& n : names) {
    EXPECT_TRUE(mm::test::read_file(a / n) == mm::test::read_file(b / n)) << n << " differs";
  }
}

TEST_F(RenderCommandTest, ConsecutiveFramesDifferWhileTheRobotMoves) {
  const fs::path dir = tmp_ / "f";
  EXPECT_RUN(render({"--frames", dir.string(), "--size", "640x360", "--duration", "0.5"}), 0);
  const Manifest m = read_manifest(dir / "frames.json");
  ASSERT_EQ(m.frames.size(), 16u);
  // Compare right of the overlay band (the overlay's clock changes anyway).
  const auto moved = [&](const mm::test::Image& p, const mm::test::Image& q) {
    long n = 0;
    for (int y = 0; y < p.height; ++y) {
      for (int x = p.width * 2 / 5; x < p.width; ++x) {
        n += std::memcmp(p.at(x, y), q.at(x, y), 3) != 0 ? 1 : 0;
      }
    }
    return n;
  };
  mm::test::Image prev = mm::test::read_png((dir / m.frames[0].file).string());
  for (size_t k = 1; k < m.frames.size(); ++k) {
    const mm::test::Image cur = mm::test::read_png((dir / m.frames[k].file).string());
    ASSERT_TRUE(cur.error.empty()) << cur.error;
    EXPECT_GT(moved(prev, cur), 20) << "frames " << k - 1 << " and " << k;
    prev = cur;
  }
}

TEST_F(RenderCommandTest, PlotIsAChartPng) {
  const fs::path dir = tmp_ / "f", plot = tmp_ / "plot.png";
  const RunResult r =
      render({"--frames", dir.string(), "--size", "160x100", "--fps", "5", "--duration", "6", "--plot", plot.string()});
  EXPECT_RUN(r, 0);
  const mm::test::Image img = mm::test::read_png(plot.string());
  ASSERT_TRUE(img.error.empty()) << img.error;
  EXPECT_EQ(img.width, 1200);
  EXPECT_GT(img.height, 500);
  // The mode line in e's colour (0x0072B2) and the rho lines (0xD62728).
  long e_pixels = 0, rho_pixels = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      e_pixels += (std::abs(p[0] - 0x00) < 8 && std::abs(p[1] - 0x72) < 8 && std::abs(p[2] - 0xB2) < 8);
      rho_pixels += (std::abs(p[0] - 0xD6) < 8 && std::abs(p[1] - 0x27) < 8 && std::abs(p[2] - 0x28) < 8);
    }
  }
  EXPECT_GT(e_pixels, 200);
  // rho, rho', eps^e, eps^e', eps^m, eps^m' in red across a 920 px panel,
  // three of them dashed (scene/switching_plots.hpp; delta^p is grey); the
  // two solid lines near 0 run along the axis, so count five half lines.
  EXPECT_GT(rho_pixels, 5 * 500);
  EXPECT_EQ(files_in(tmp_), (std::vector<std::string>{"f", "plot.png"}));
}

// The default 30 fps does not divide dt = 1 ms, and frames.json says which
// step each frame shows: no note then; an --fps the user chose gets one.
TEST_F(RenderCommandTest, TheDtNoteIsForAChosenFpsOnly) {
  const RunResult quiet = render({"--frames", (tmp_ / "a").string(), "--size", "160x100", "--duration", "0.2"});
  EXPECT_RUN(quiet, 0);
  EXPECT_EQ(quiet.err.find("not a multiple of sim.dt"), std::string::npos) << quiet.err;
  const RunResult noted =
      render({"--frames", (tmp_ / "b").string(), "--size", "160x100", "--duration", "0.2", "--fps", "30"});
  EXPECT_RUN(noted, 0);
  EXPECT_NE(noted.err.find("1/fps is not a multiple of sim.dt"), std::string::npos) << noted.err;
}

// ---- Bad input: exit 2, a message naming the option or path, no output ----

TEST_F(RenderCommandTest, ZeroFpsIsRefused) {
  const fs::path dir = tmp_ / "f";
  const RunResult r = render({"--frames", dir.string(), "--fps", "0"});
  EXPECT_RUN(r, 2);
  EXPECT_NE(r.err.find("--fps 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(RenderCommandTest, MalformedSizeIsRefused) {
  const fs::path dir = tmp_ / "f";
  for (const std::string size : {"12x", "x200", "1280", "0x10", "1280x720x3", "-5x10", "99999x10"}) {
    const RunResult r = render({"--frames", dir.string(), "--size", size});
    EXPECT_EQ(r.exit_code, 2) << describe(last_args_, r);
    EXPECT_NE(r.err.find("--size " + size), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(RenderCommandTest, MissingFramesOptionIsRefused) {
  const RunResult r = render({"--duration", "1"});
  EXPECT_RUN(r, 2);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

TEST_F(RenderCommandTest, UnwritableDirectoryNamesThePathAndLeavesNothing) {
  const fs::path afile = tmp_ / "afile";
  std::ofstream(afile) << "not a directory";
  const fs::path dir = afile / "frames";  // unwritable even for root
  const RunResult r = render({"--frames", dir.string(), "--duration", "0.1"});
  EXPECT_RUN(r, 2);
  EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
  EXPECT_EQ(files_in(tmp_), std::vector<std::string>{"afile"});
  EXPECT_EQ(mm::test::read_file(afile), "not a directory");

  // --frames naming an existing regular file.
  const RunResult f = render({"--frames", afile.string(), "--duration", "0.1"});
  EXPECT_RUN(f, 2);
  EXPECT_NE(f.err.find("not a directory"), std::string::npos) << f.err;
}

// A full disk ends the run; the frames finished before it stay, each a
// complete PNG (for --resume, render_faults_test), and nothing else does.
TEST_F(RenderCommandTest, FullDiskNamesTheFrameAndKeepsOnlyCompleteFrames) {
  const fs::path mnt = tmp_ / "small_disk";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=200k") != 0) {
    GTEST_SKIP() << "cannot mount a 200 KB tmpfs here (" << std::strerror(errno)
                 << "); the full-disk case needs one (render_faults_test covers EFBIG)";
  }
  const fs::path dir = mnt / "frames";
  const RunResult r = render({"--frames", dir.string(), "--duration", "1"});
  std::vector<std::string> bad;
  long frames = 0;
  for (const std::string& name : files_in(dir)) {
    if (name == "frames.json") continue;
    const mm::test::Image img = mm::test::read_png((dir / name).string());
    if (name.find(".tmp.") != std::string::npos || !img.error.empty()) bad.push_back(name);
    ++frames;
  }
  const std::string manifest = mm::test::read_file(dir / "frames.json");
  ::umount2(mnt.c_str(), MNT_DETACH);
  EXPECT_RUN(r, 2);
  EXPECT_NE(r.err.find(dir.string() + "/frame_0000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(bad.empty()) << bad.size() << " bad files, e.g. " << bad.front();
  EXPECT_LT(frames, 31);
  EXPECT_NE(manifest.find("\"complete\": false"), std::string::npos) << manifest;
}

// --panel draws the window's ImGui panel, docked on the right, into every
// frame: its region changes, and shows the panel's blue section headers.
TEST_F(RenderCommandTest, PanelFramesContainThePanel) {
  const fs::path with = tmp_ / "with", without = tmp_ / "without";
  EXPECT_RUN(render({"--frames", with.string(), "--duration", "0.2", "--fps", "10", "--panel"}), 0);
  EXPECT_RUN(render({"--frames", without.string(), "--duration", "0.2", "--fps", "10"}), 0);
  const mm::test::Image a = mm::test::read_png((with / "frame_000002.png").string());
  const mm::test::Image b = mm::test::read_png((without / "frame_000002.png").string());
  ASSERT_TRUE(a.error.empty() && b.error.empty()) << a.error << b.error;
  const int x0 = a.width - 400;  // inside the panel (at most 440 px wide)
  const auto headers = [&](const mm::test::Image& img) {
    long n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = x0; x < img.width; ++x) {
        const std::uint8_t* p = img.at(x, y);
        n += (p[2] > 200 && p[2] - p[0] > 40) ? 1 : 0;
      }
    }
    return n;
  };
  long differ = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = x0; x < a.width; ++x) differ += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
  }
  EXPECT_GT(differ, 400L * a.height / 2) << "the panel region looks like the plain frame";
  const long with_panel = headers(a), plain = headers(b);
  EXPECT_GT(with_panel, 3000) << "no section headers in the panel region";
  EXPECT_GT(with_panel, 5 * plain);
}

// --panel-sections draws only the sections named, each open: Switching's
// fields, closed by default, are drawn; Plots, not named, is not. A panel
// longer than the frame is drawn, with a note that says so. The key hints
// never are.
TEST_F(RenderCommandTest, PanelSectionsDrawOnlyTheChosenOnesOpen) {
  int runs = 0;
  const auto items = [&](const std::vector<std::string>& extra) {
    const fs::path dir = tmp_ / std::to_string(++runs);
    std::vector<std::string> args = {"--frames",
                                     dir.string(),
                                     "--duration",
                                     "0.01",
                                     "--panel",
                                     "--print-item",
                                     "controller.rho_switch",
                                     "--print-item",
                                     "section.Plots",
                                     "--print-item",
                                     "panel.keys"};
    args.insert(args.end(), extra.begin(), extra.end());
    return render(args);
  };
  const RunResult plain = items({});
  EXPECT_RUN(plain, 0);
  EXPECT_NE(plain.out.find("item controller.rho_switch not found"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("item section.Plots at "), std::string::npos) << plain.out;
  // The window's key hints do nothing in a PNG: not drawn offline.
  EXPECT_NE(plain.out.find("item panel.keys not found"), std::string::npos) << plain.out;
  EXPECT_EQ(plain.err.find("cut off"), std::string::npos) << plain.err;

  const RunResult chosen = items({"--panel-sections", "switching"});
  EXPECT_RUN(chosen, 0);
  EXPECT_NE(chosen.out.find("item controller.rho_switch at "), std::string::npos) << chosen.out;
  EXPECT_NE(chosen.out.find("item section.Plots not found"), std::string::npos) << chosen.out;
  EXPECT_EQ(chosen.err.find("cut off"), std::string::npos) << chosen.err;

  const RunResult longer = items({"--panel-sections", "switching,joints,conditions,plots"});
  EXPECT_RUN(longer, 0);
  EXPECT_NE(longer.err.find("below the 720 px frame, so its last rows are cut off"), std::string::npos) << longer.err;
}

TEST_F(RenderCommandTest, BadPanelSectionsAreRefusedBeforeAnyFrame) {
  const struct {
    std::vector<std::string> args;
    std::string says;
  } cases[] = {
      {{"--panel", "--panel-sections", "joints,foo"},
       "option '--panel-sections joints,foo': unknown section 'foo'; give a comma-separated list of simulation, "},
      {{"--panel", "--panel-sections", "joints,,plots"}, "'--panel-sections joints,,plots': an empty section name"},
      {{"--panel", "--panel-sections", "plots,plots"}, "section 'plots' is given twice"},
      {{"--panel-sections", "plots"}, "'--panel-sections plots': chooses the panel's sections, so it needs --panel"},
  };
  for (const auto& c : cases) {
    const fs::path dir = tmp_ / "none";
    std::vector<std::string> args = {"--frames", dir.string(), "--duration", "0.1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = render(args);
    EXPECT_RUN(r, 2);
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir));
  }
}

// Without the font file (MMSIM_FONT_DIR names an empty directory) the
// frames are drawn with ProggyClean and ASCII labels: one note, no crash.
TEST_F(RenderCommandTest, WithoutTheFontFileLabelsAreAsciiWithOneNote) {
  const fs::path fonts = tmp_ / "no-fonts", with = tmp_ / "with", without = tmp_ / "without";
  fs::create_directories(fonts);
  const std::vector<std::string> args = {"--duration", "0.1", "--fps", "10", "--panel", "--size", "640x360"};
  std::vector<std::string> a = args, b = args;
  a.insert(a.end(), {"--frames", with.string()});
  b.insert(b.end(), {"--frames", without.string()});
  // The rest of the environment stays: the sanitizer build's LSAN_OPTIONS
  // (its suppressions of Mesa's leaks) and Mesa's driver choice.
  const RunResult r = render(b, mm::test::environment_with({"MMSIM_FONT_DIR=" + fonts.string()}));
  EXPECT_RUN(r, 0);
  std::size_t notes = 0;
  for (std::size_t at = r.err.find("note: font"); at != std::string::npos; at = r.err.find("note: font", at + 1)) {
    ++notes;
  }
  EXPECT_EQ(notes, 1u) << r.err;
  EXPECT_NE(r.err.find("symbols are drawn in ASCII"), std::string::npos) << r.err;
  const RunResult ok = render(a);
  EXPECT_RUN(ok, 0);
  EXPECT_EQ(ok.err.find("note: font"), std::string::npos) << ok.err;
  const mm::test::Image p = mm::test::read_png((with / "frame_000000.png").string());
  const mm::test::Image q = mm::test::read_png((without / "frame_000000.png").string());
  ASSERT_TRUE(p.error.empty() && q.error.empty()) << p.error << q.error;
  // The overlay's text is another font: its pixels differ.
  long differ = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 200; ++x) differ += std::memcmp(p.at(x, y), q.at(x, y), 3) != 0;
  }
  EXPECT_GT(differ, 200);
}

TEST_F(RenderCommandTest, PanelRendersAreByteIdentical) {
  const fs::path a = tmp_ / "a", b = tmp_ / "b";
  for (const fs::path& d : {a, b}) {
    EXPECT_RUN(render({"--frames", d.string(), "--size", "640x360", "--duration", "0.1", "--fps", "10", "--panel"}), 0);
  }
  const std::vector<std::string> names = files_in(a);
  ASSERT_EQ(names, files_in(b));
  for (const std::string& n : names) {
    EXPECT_TRUE(mm::test::read_file(a / n) == mm::test::read_file(b / n)) << n << " differs";
  }
}

TEST_F(RenderCommandTest, VideoWithoutFfmpegIsRefusedBeforeRendering) {
  const fs::path dir = tmp_ / "f";
  const RunResult r =
      render({"--frames", dir.string(), "--video", (tmp_ / "v.mp4").string()}, {"PATH=" + tmp_.string()});
  EXPECT_RUN(r, 2);
  EXPECT_NE(r.err.find("ffmpeg is not on PATH"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(tmp_), std::vector<std::string>{});
}

TEST_F(RenderCommandTest, VideoThroughFfmpeg) {
  if (mm::test::run_binary("/bin/sh", {"-c", "command -v ffmpeg"}).exit_code != 0) {
    GTEST_SKIP() << "ffmpeg is not on PATH";
  }
  const fs::path dir = tmp_ / "f", video = tmp_ / "clip.mp4";
  const RunResult r =
      render({"--frames", dir.string(), "--size", "320x200", "--duration", "0.5", "--video", video.string()});
  EXPECT_RUN(r, 0);
  const std::string bytes = mm::test::read_file(video);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");  // an MP4 box
  EXPECT_EQ(files_in(tmp_), (std::vector<std::string>{"clip.mp4", "f"}));

  // Odd sizes cannot be yuv420p.
  const RunResult odd = render({"--frames", dir.string(), "--size", "321x200", "--video", (tmp_ / "odd.mp4").string()});
  EXPECT_EQ(odd.exit_code, 2) << describe(last_args_, odd);
  EXPECT_NE(odd.err.find("--size 321x200"), std::string::npos) << odd.err;
}

// --video alone writes the video and nothing else, in the format its
// extension names: a GIF (palette pass, any size) and a WebM.
TEST_F(RenderCommandTest, VideoAloneInEachFormatWritesNoFrames) {
  if (mm::test::run_binary("/bin/sh", {"-c", "command -v ffmpeg"}).exit_code != 0) {
    GTEST_SKIP() << "ffmpeg is not on PATH";
  }
  const fs::path gif = tmp_ / "run.GIF", webm = tmp_ / "run.webm";
  EXPECT_RUN(render({"--size", "161x101", "--duration", "0.5", "--fps", "10", "--video", gif.string()}), 0);
  const std::string g = mm::test::read_file(gif);
  EXPECT_EQ(g.substr(0, 6), "GIF89a");
  // The logical screen size, little-endian, as --size asked.
  EXPECT_EQ(static_cast<unsigned char>(g[6]) | (static_cast<unsigned char>(g[7]) << 8), 161);
  EXPECT_EQ(static_cast<unsigned char>(g[8]) | (static_cast<unsigned char>(g[9]) << 8), 101);
  // One palette for the clip (the global colour table), frames after it.
  EXPECT_NE(static_cast<unsigned char>(g[10]) & 0x80, 0);
  EXPECT_RUN(render({"--size", "160x100", "--duration", "0.5", "--fps", "10", "--video", webm.string()}), 0);
  EXPECT_EQ(mm::test::read_file(webm).substr(0, 4), std::string("\x1A\x45\xDF\xA3"));  // EBML, as WebM starts
  EXPECT_EQ(files_in(tmp_), (std::vector<std::string>{"run.GIF", "run.webm"}));
}

// A format is refused before anything is rendered or written, naming the
// formats that work: by its extension, and by what this ffmpeg lists (a
// stand-in ffmpeg on PATH that has no VP9 encoder).
TEST_F(RenderCommandTest, VideoFormatsThatCannotBeWrittenAreRefusedFirst) {
  const RunResult xyz = render({"--video", (tmp_ / "run.xyz").string()});
  EXPECT_RUN(xyz, 2);
  EXPECT_NE(xyz.err.find("'--video " + (tmp_ / "run.xyz").string() + "'"), std::string::npos) << xyz.err;
  EXPECT_NE(xyz.err.find(".mp4, .webm or .gif"), std::string::npos) << xyz.err;
  EXPECT_EQ(xyz.err.find("--resume"), std::string::npos) << xyz.err;

  const fs::path bin = tmp_ / "bin";
  fs::create_directory(bin);
  {
    std::ofstream fake(bin / "ffmpeg");
    fake << "#!/bin/sh\necho ' V....D libx264              libx264 H.264'\necho ' V..... gif                  GIF'\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const RunResult vp9 =
      render({"--video", (tmp_ / "run.webm").string()}, mm::test::environment_with({"PATH=" + bin.string()}));
  EXPECT_RUN(vp9, 2);
  EXPECT_NE(vp9.err.find("no 'libvpx-vp9' encoder"), std::string::npos) << vp9.err;
  EXPECT_NE(vp9.err.find("formats that work here: .mp4 or .gif"), std::string::npos) << vp9.err;
  EXPECT_EQ(files_in(tmp_), std::vector<std::string>{"bin"});

  // An ffmpeg that stops at once: the render ends with exit 2, the frames
  // written stay, and the note does not offer --resume, which --video refuses.
  {
    std::ofstream fake(bin / "ffmpeg");
    fake << "#!/bin/sh\ncase \"$2\" in -encoders) echo ' V....D libx264              libx264 H.264';; *) exit 1;; "
            "esac\n";
  }
  const RunResult died = render({"--frames", (tmp_ / "f").string(), "--size", "160x100", "--duration", "2", "--video",
                                 (tmp_ / "run.mp4").string()},
                                mm::test::environment_with({"PATH=" + bin.string()}));
  EXPECT_RUN(died, 2);
  EXPECT_NE(died.err.find("run.mp4"), std::string::npos) << died.err;
  EXPECT_EQ(died.err.find("--resume"), std::string::npos) << died.err;
  EXPECT_FALSE(fs::exists(tmp_ / "run.mp4"));

  const RunResult neither = render({});
  EXPECT_RUN(neither, 2);
  EXPECT_NE(neither.err.find("'--frames DIR' or '--video FILE' is required"), std::string::npos) << neither.err;
}

}  // namespace

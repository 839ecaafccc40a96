// `mmsim-headless render` when its output fails mid-run, and --resume.
//
// Faults are made in ways that work as root (CI) and as a normal user:
// a file size limit (prlimit --fsize, so a write past it fails with EFBIG,
// like a full disk) and the frames directory replaced by a regular file
// while the render runs. After a fault: exit 2, a message naming the file
// and the cause, every frame on disk complete, nothing half-written, and
// frames.json valid. --resume then gives the frames of an uninterrupted run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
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

std::string frame_name(long k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", k);
  return name;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool is_temporary(const std::string& name) { return name.find(".tmp.") != std::string::npos; }

// The frames listed in a frames.json, and its "complete" flag.
struct Listing {
  bool parsed = false, complete = false;
  std::vector<std::string> files;
};

Listing read_listing(const fs::path& path) {
  const std::string text = mm::test::read_file(path);
  Listing l;
  std::smatch m;
  // Written in one piece by manifest_json: it starts with '{' and ends "}\n".
  if (text.empty() || text.front() != '{' || text.substr(text.size() - 2) != "}\n") return l;
  if (!std::regex_search(text, m, std::regex("\"complete\": (true|false)"))) return l;
  l.complete = m[1].str() == "true";
  const std::regex file_re("\"file\": \"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), file_re); it != std::sregex_iterator(); ++it) {
    l.files.push_back((*it)[1].str());
  }
  l.parsed = true;
  return l;
}

class RenderFaultsTest : public ::testing::Test {
 protected:
  RenderFaultsTest() {
    tmp_ = fs::temp_directory_path() / ("render_faults_test." + std::to_string(::getpid()) + "." +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  ~RenderFaultsTest() override { fs::remove_all(tmp_); }

  static std::vector<std::string> render_args(const fs::path& dir, std::vector<std::string> more) {
    std::vector<std::string> a = {"render", "--frames", dir.string()};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
  // Every frame_*.png in dir decodes as a complete width x height PNG, and
  // they are frame_000000 .. frame_(n-1) without a gap. Returns n.
  static long check_frames_complete(const fs::path& dir, int width, int height) {
    long n = 0;
    for (const std::string& name : files_in(dir)) {
      if (name.rfind("frame_", 0) != 0 || is_temporary(name)) continue;
      EXPECT_EQ(name, frame_name(n)) << "a gap before " << name;
      const mm::test::Image img = mm::test::read_png((dir / name).string());
      EXPECT_TRUE(img.error.empty()) << name << ": " << img.error;
      EXPECT_EQ(img.width, width) << name;
      EXPECT_EQ(img.height, height) << name;
      ++n;
    }
    return n;
  }
  // The files of a and b are the same, byte for byte.
  static void expect_same_files(const fs::path& a, const fs::path& b) {
    const std::vector<std::string> names = files_in(a);
    ASSERT_EQ(names, files_in(b));
    for (const std::string& n : names) {
      EXPECT_TRUE(mm::test::read_file(a / n) == mm::test::read_file(b / n)) << n << " differs";
    }
  }

  fs::path tmp_;
};

std::string describe(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

// Frames grow as the trail and the ghost poses (one a second) accumulate, so
// a size limit between the early and the late frames' sizes lets the first
// frames through and stops a later one, like a disk that fills up.
TEST_F(RenderFaultsTest, FileSizeLimitMidRunKeepsCompleteFramesAndResumeMatchesAFullRun) {
  const std::vector<std::string> opts = {"--size", "160x100", "--fps", "10", "--duration", "4"};
  const fs::path ref = tmp_ / "ref", dir = tmp_ / "cut";
  const RunResult full = mm::test::run_binary(kBin, render_args(ref, opts));
  ASSERT_EQ(full.exit_code, 0) << describe(full);
  std::vector<std::uintmax_t> sizes;
  for (long k = 0; k < 41; ++k) sizes.push_back(fs::file_size(ref / frame_name(k)));
  const std::uintmax_t limit = *std::max_element(sizes.begin(), sizes.begin() + 10);
  const auto over = std::find_if(sizes.begin(), sizes.end(), [&](auto s) { return s > limit; });
  ASSERT_NE(over, sizes.end()) << "the frames do not grow; no limit between them";
  const long cut = over - sizes.begin();
  ASSERT_GE(fs::file_size(ref / "frames.json"), 0u);

  std::vector<std::string> limited = {"--fsize=" + std::to_string(limit), kBin};
  const std::vector<std::string> args = render_args(dir, opts);
  limited.insert(limited.end(), args.begin(), args.end());
  const RunResult r = mm::test::run_binary("/usr/bin/prlimit", limited);
  ASSERT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("cannot write '" + (dir / frame_name(cut)).string() + "': File too large"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--resume continues from frame " + std::to_string(cut)), std::string::npos) << r.err;

  // Frames 0 .. cut-1, exactly those of the full run; no temporaries.
  EXPECT_EQ(check_frames_complete(dir, 160, 100), cut);
  for (const std::string& name : files_in(dir)) EXPECT_FALSE(is_temporary(name)) << name;
  for (long k = 0; k < cut; ++k) {
    EXPECT_TRUE(mm::test::read_file(dir / frame_name(k)) == mm::test::read_file(ref / frame_name(k))) << k;
  }
  // frames.json is whole, says the render is incomplete, and lists only
  // frames that are there (all of them if it still fitted under the limit).
  const Listing listing = read_listing(dir / "frames.json");
  ASSERT_TRUE(listing.parsed) << mm::test::read_file(dir / "frames.json");
  EXPECT_FALSE(listing.complete);
  EXPECT_LE(static_cast<long>(listing.files.size()), cut);
  for (const std::string& f : listing.files) EXPECT_TRUE(fs::exists(dir / f)) << f;

  std::vector<std::string> again = render_args(dir, opts);
  again.push_back("--resume");
  const RunResult resumed = mm::test::run_binary(kBin, again);
  ASSERT_EQ(resumed.exit_code, 0) << describe(resumed);
  EXPECT_NE(resumed.out.find("frames 0 .. " + std::to_string(cut - 1) + " were already complete"), std::string::npos)
      << resumed.out;
  expect_same_files(dir, ref);  // every frame and frames.json
}

// The directory is moved away and a regular file put at its path while the
// render runs: the next frame cannot be created (or, caught between the
// move and the new file, finds no directory).
TEST_F(RenderFaultsTest, DirectoryReplacedByAFileMidRunEndsCleanlyAndResumes) {
  const fs::path dir = tmp_ / "frames", moved = tmp_ / "moved";
  const std::vector<std::string> opts = {"--size", "160x100", "--fps", "30", "--duration", "20"};
  std::vector<std::string> script = {"-c",
                                     "\"$0\" \"$@\" & pid=$!\n"
                                     "while [ ! -e '" +
                                         (dir / frame_name(5)).string() +
                                         "' ] && kill -0 $pid 2>/dev/null; do\n"
                                         "  sleep 0.002\n"
                                         "done\n"
                                         "mv '" +
                                         dir.string() + "' '" + moved.string() + "' && echo x > '" + dir.string() +
                                         "'\n"
                                         "wait $pid",
                                     kBin};
  const std::vector<std::string> args = render_args(dir, opts);
  script.insert(script.end(), args.begin(), args.end());
  const RunResult r = mm::test::run_binary("/bin/sh", script);
  ASSERT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("cannot write '" + dir.string() + "/frame_"), std::string::npos) << r.err;
  // ENOTDIR once the file is there; ENOENT if a frame came between the two.
  EXPECT_TRUE(r.err.find("Not a directory") != std::string::npos ||
              r.err.find("No such file or directory") != std::string::npos)
      << r.err;
  EXPECT_EQ(mm::test::read_file(dir), "x\n");  // the file put there is untouched

  // What the run wrote is in the moved directory: complete frames, and
  // frames.json from the start (the rewrite after the fault could not reach
  // the directory). A frame being written at the moment of the move can
  // only leave its temporary there, under no final name.
  const long kept = check_frames_complete(moved, 160, 100);
  EXPECT_GE(kept, 6);
  const std::vector<std::string> names = files_in(moved);
  EXPECT_LE(std::count_if(names.begin(), names.end(), is_temporary), 1);
  const Listing listing = read_listing(moved / "frames.json");
  ASSERT_TRUE(listing.parsed) << mm::test::read_file(moved / "frames.json");
  EXPECT_FALSE(listing.complete);

  fs::remove(dir);
  fs::rename(moved, dir);
  std::vector<std::string> again = render_args(dir, opts);
  again.push_back("--resume");
  const RunResult resumed = mm::test::run_binary(kBin, again);
  ASSERT_EQ(resumed.exit_code, 0) << describe(resumed);
  EXPECT_EQ(check_frames_complete(dir, 160, 100), 601);
  const Listing done = read_listing(dir / "frames.json");
  EXPECT_TRUE(done.complete);
  EXPECT_EQ(done.files.size(), 601u);
}

// A truncated frame and a missing one: --resume keeps the frames before the
// first damaged one and renders the rest again, as in a full run.
TEST_F(RenderFaultsTest, ResumeRendersAgainFromTheFirstDamagedFrame) {
  const std::vector<std::string> opts = {"--size", "160x100", "--fps", "10", "--duration", "1.5"};
  const fs::path ref = tmp_ / "ref", dir = tmp_ / "dir";
  ASSERT_EQ(mm::test::run_binary(kBin, render_args(ref, opts)).exit_code, 0);
  fs::copy(ref, dir);
  const std::string frame7 = mm::test::read_file(dir / frame_name(7));
  std::ofstream(dir / frame_name(7), std::ios::binary | std::ios::trunc) << frame7.substr(0, frame7.size() / 2);
  fs::remove(dir / frame_name(9));
  std::vector<std::string> again = render_args(dir, opts);
  again.push_back("--resume");
  const RunResult r = mm::test::run_binary(kBin, again);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("frames 0 .. 6 were already complete"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames written   9"), std::string::npos) << r.out;  // 7 .. 15
  expect_same_files(dir, ref);
}

// --panel frames depend on the frames before them (the panel's plots): the
// resumed run replays the panel over the frames it keeps.
TEST_F(RenderFaultsTest, ResumeWithThePanelMatchesAFullRun) {
  const std::vector<std::string> opts = {"--size", "640x360", "--fps", "10", "--duration", "0.7", "--panel"};
  const fs::path ref = tmp_ / "ref", dir = tmp_ / "dir";
  ASSERT_EQ(mm::test::run_binary(kBin, render_args(ref, opts)).exit_code, 0);
  fs::copy(ref, dir);
  for (long k = 4; k < 8; ++k) fs::remove(dir / frame_name(k));
  std::vector<std::string> again = render_args(dir, opts);
  again.push_back("--resume");
  const RunResult r = mm::test::run_binary(kBin, again);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  expect_same_files(dir, ref);
}

// The sections drawn are part of the picture: another --panel-sections is
// refused, and a frames.json from before the option (no "panel_sections")
// resumes as a render of every section.
TEST_F(RenderFaultsTest, ResumeComparesThePanelSections) {
  const std::vector<std::string> opts = {"--size", "640x360", "--fps", "10", "--duration", "0.3", "--panel"};
  const fs::path dir = tmp_ / "dir";
  ASSERT_EQ(mm::test::run_binary(kBin, render_args(dir, opts)).exit_code, 0);
  std::vector<std::string> other = render_args(dir, opts);
  other.insert(other.end(), {"--panel-sections", "plots", "--resume"});
  const RunResult r = mm::test::run_binary(kBin, other);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("different --panel-sections (panel_sections  there, plots now)"), std::string::npos) << r.err;

  std::string manifest = mm::test::read_file(dir / "frames.json");
  const std::string key = "\"panel_sections\": \"\", ";
  const std::size_t at = manifest.find(key);
  ASSERT_NE(at, std::string::npos) << manifest;
  manifest.erase(at, key.size());
  std::ofstream(dir / "frames.json", std::ios::binary) << manifest;
  std::vector<std::string> same = render_args(dir, opts);
  same.push_back("--resume");
  const RunResult ok = mm::test::run_binary(kBin, same);
  EXPECT_EQ(ok.exit_code, 0) << describe(ok);
  EXPECT_NE(ok.out.find("were already complete"), std::string::npos) << ok.out;
}

// A cooperative render resumes like a single robot's: the same loop.
TEST_F(RenderFaultsTest, ResumeOfACooperativeRenderMatchesAFullRun) {
  const std::vector<std::string> opts = {"coop_bar", "--size", "160x100", "--fps", "10", "--duration", "1"};
  const fs::path ref = tmp_ / "ref", dir = tmp_ / "dir";
  ASSERT_EQ(mm::test::run_binary(kBin, render_args(ref, opts)).exit_code, 0);
  fs::copy(ref, dir);
  for (long k = 5; k < 11; ++k) fs::remove(dir / frame_name(k));
  std::vector<std::string> again = render_args(dir, opts);
  again.push_back("--resume");
  const RunResult r = mm::test::run_binary(kBin, again);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("frames 0 .. 4 were already complete"), std::string::npos) << r.out;
  expect_same_files(dir, ref);
}

TEST_F(RenderFaultsTest, ResumeRefusesOtherArgumentsAndSaysWhich) {
  const fs::path dir = tmp_ / "dir";
  const std::vector<std::string> opts = {"--size", "160x100", "--fps", "10", "--duration", "0.5"};
  ASSERT_EQ(mm::test::run_binary(kBin, render_args(dir, opts)).exit_code, 0);
  const std::string manifest = mm::test::read_file(dir / "frames.json");

  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const Case cases[] = {
      {{"--size", "160x100", "--fps", "5", "--duration", "0.5"}, "different --fps (fps 10 there, 5 now)"},
      {{"--size", "320x200", "--fps", "10", "--duration", "0.5"}, "different --size"},
      {{"--size", "160x100", "--fps", "10", "--duration", "1"}, "different --duration"},
      {{"--size", "160x100", "--fps", "10", "--duration", "0.5", "--panel"}, "different --panel"},
      {{"--size", "160x100", "--fps", "10", "--duration", "0.5", "--set", "controller.k_e=2"},
       "different SCENARIO and --set"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = render_args(dir, c.args);
    args.push_back("--resume");
    const RunResult r = mm::test::run_binary(kBin, args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("option '--resume': cannot continue the render in '" + (dir / "frames.json").string() + "'"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  EXPECT_EQ(mm::test::read_file(dir / "frames.json"), manifest);  // untouched
  EXPECT_EQ(check_frames_complete(dir, 160, 100), 6);

  // Nothing to resume from; and a video cannot be continued.
  const fs::path empty = tmp_ / "empty";
  std::vector<std::string> none = render_args(empty, opts);
  none.push_back("--resume");
  const RunResult r = mm::test::run_binary(kBin, none);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("there is no frames.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(empty));
  none.insert(none.end(), {"--video", (tmp_ / "v.mp4").string()});
  const RunResult v = mm::test::run_binary(kBin, none);
  EXPECT_EQ(v.exit_code, 2) << describe(v);
  EXPECT_NE(v.err.find("'--resume' cannot be combined with '--video'"), std::string::npos) << v.err;
  // --print-item names a panel field: without --panel it is refused, and no frame is written.
  const RunResult p = mm::test::run_binary(
      kBin, {"render", "--frames", (tmp_ / "p").string(), "--duration", "0.1", "--print-item", "panel.end"});
  EXPECT_EQ(p.exit_code, 2) << describe(p);
  EXPECT_NE(p.err.find("'--print-item panel.end': names a panel field, so it needs --panel"), std::string::npos)
      << p.err;
  EXPECT_FALSE(fs::exists(tmp_ / "p"));
}

}  // namespace

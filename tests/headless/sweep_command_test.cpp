// mmsim-headless sweep, sweep-merge and run --sample end to end: shards
// merged equal the unsharded file, a row is replayed by run --sample with the
// Box2D world and a trace, interrupted sweeps resume to the same file, and
// a full disk, a vanished directory and bad arguments end with exit 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <map>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/study/sweep_csv.hpp"
#include "support/read_file.hpp"
#include "support/run_binary.hpp"

namespace mm {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_binary;
using test::RunResult;

const std::string kBin = MMSIM_HEADLESS_BIN;

void write_file(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The lines of a results file with the wall_s field blanked: everything
// else must match byte for byte.
std::vector<std::string> without_wall(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  long wall = -1;
  while (std::getline(in, line)) {
    if (line.rfind("index,", 0) == 0) {
      const auto names = study::split_csv(line);
      wall = std::find(names.begin(), names.end(), "wall_s") - names.begin();
    } else if (wall >= 0 && line[0] != '#') {
      // wall_s is the field before the (quoted, last) reason.
      size_t start = 0;
      for (long f = 0; f < wall; ++f) start = line.find(',', start) + 1;
      line.replace(start, line.find(',', start) - start, "W");
    }
    lines.push_back(line);
  }
  return lines;
}

size_t data_rows(const std::string& text) {
  size_t n = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) n += !line.empty() && line[0] != '#' && line.rfind("index,", 0) != 0;
  return n;
}

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A child that runs while the test acts on its output.
struct Child {
  pid_t pid = -1;
  std::string err_path;
  Child(const std::vector<std::string>& args, const std::string& err) : err_path(err) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> text = cat({kBin}, args);
    std::vector<char*> argv;
    for (std::string& s : text) argv.push_back(s.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid, kBin.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  // Exit code, or -1 after killing it when it outlives `timeout_s`.
  int wait(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

// Waits until `path` holds at least `rows` data rows; false after 60 s.
bool wait_for_rows(const std::string& path, size_t rows) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    if (data_rows(read_file(path)) >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

class SweepCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = "/tmp/mmsim-sweep-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << std::strerror(errno);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  RunResult sweep(const std::vector<std::string>& args, const std::string& out) {
    return run_binary(kBin, cat(cat({"sweep"}, args), {"--out", path(out)}));
  }
  std::string dir_;
};

// A short sweep with a --vary and a --set.
const std::vector<std::string> kArgs = {"--samples", "12",     "--duration",           "3",     "--seed",
                                        "5",         "--vary", "controller.k_e=0.5:2", "--set", "controller.k_m=1.5"};

TEST_F(SweepCommandTest, ShardsMergedEqualTheUnshardedRun) {
  const RunResult full = sweep(cat(kArgs, {"--threads", "2"}), "full.csv");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const std::string text = read_file(path("full.csv"));
  EXPECT_EQ(data_rows(text), 12u);
  EXPECT_EQ(sweep(cat(kArgs, {"--threads", "1"}), "one.csv").exit_code, 0);
  EXPECT_EQ(without_wall(read_file(path("one.csv"))), without_wall(text)) << "depends on --threads";

  std::vector<std::string> merge = {"sweep-merge", path("merged.csv")};
  for (int i = 0; i < 3; ++i) {
    const std::string name = "shard" + std::to_string(i) + ".csv";
    const RunResult r = sweep(cat(kArgs, {"--shard", std::to_string(i) + "/3", "--threads", "1"}), name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(data_rows(read_file(path(name))), 4u);
    merge.push_back(path(name));
  }
  // Out of order on the command line: the merge sorts by index.
  std::swap(merge[2], merge[4]);
  const RunResult m = run_binary(kBin, merge);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(without_wall(read_file(path("merged.csv"))), without_wall(text));
  EXPECT_NE(m.err.find("sweep: 12 samples"), std::string::npos) << m.err;
}

// The data rows of a results file, each split into fields.
std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line.rfind("index,", 0) != 0) out.push_back(study::split_csv(line));
  }
  return out;
}

// The lines of stderr from "compare" on, but the labels (A: and B:).
std::string comparison(const std::string& err) {
  std::string out;
  std::istringstream in(err.substr(std::min(err.find("paired "), err.size())));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("wrote ", 0) != 0 && line.rfind("compare ", 0) != 0 && line.find("B: ") == std::string::npos) {
      out += line + "\n";
    }
  }
  return out;
}

// --compare: each sample once per value, from one start, in rows index,
// sample, KEY; each value's rows are those of a plain sweep with that
// value --set (but index and wall_s); sweep-compare of those two plain
// sweeps prints the same comparison as --compare does.
TEST_F(SweepCommandTest, CompareRunsEachValueOnTheSameStartsAsPlainSweeps) {
  const std::vector<std::string> base = {"--samples", "8", "--duration", "12", "--seed", "3"};
  const RunResult c = sweep(cat(base, {"--compare", "controller.rho_switch=3.5,4.5"}), "c.csv");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string text = read_file(path("c.csv"));
  EXPECT_NE(text.find("\nindex,sample,controller.rho_switch,status,"), std::string::npos) << text.substr(0, 400);
  const std::vector<std::vector<std::string>> rows = rows_of(text);
  ASSERT_EQ(rows.size(), 16u);
  std::map<std::string, std::vector<std::vector<std::string>>> by_value;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][0], std::to_string(r));
    EXPECT_EQ(rows[r][1], std::to_string(r / 2));
    EXPECT_EQ(rows[r][2], r % 2 == 0 ? "3.5" : "4.5");
    by_value[rows[r][2]].push_back(rows[r]);
  }
  for (const std::string v : {"3.5", "4.5"}) {
    ASSERT_EQ(sweep(cat(base, {"--set", "controller.rho_switch=" + v}), v + ".csv").exit_code, 0);
    const std::vector<std::vector<std::string>> plain = rows_of(read_file(path(v + ".csv")));
    ASSERT_EQ(plain.size(), 8u);
    for (std::size_t i = 0; i < plain.size(); ++i) {
      // The same start and the same results: drop index, sample, KEY and
      // the wall time (the field before the reason).
      std::vector<std::string> mine(by_value[v][i].begin() + 3, by_value[v][i].end());
      std::vector<std::string> theirs(plain[i].begin() + 1, plain[i].end());
      mine[mine.size() - 2] = theirs[theirs.size() - 2] = "W";
      EXPECT_EQ(mine, theirs) << "sample " << i << " under " << v;
    }
  }
  const RunResult pair = run_binary(kBin, {"sweep-compare", path("3.5.csv"), path("4.5.csv")});
  ASSERT_EQ(pair.exit_code, 0) << pair.err;
  EXPECT_NE(comparison(c.err).find("paired           8 samples ran on both sides"), std::string::npos) << c.err;
  EXPECT_EQ(comparison(pair.out), comparison(c.err));
}

// A start drawn under the first value that another value's limits leave
// out is that value's row, rejected, naming the joint and the value; a
// --compare sweep cannot be paired again, and values must be two or more.
TEST_F(SweepCommandTest, CompareRejectsAStartOutsideAValuesLimits) {
  const RunResult c = sweep({"--samples", "10", "--duration", "2", "--compare", "joints.2.min=-2,0"}, "c.csv");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  long rejected = 0;
  for (const std::vector<std::string>& row : rows_of(read_file(path("c.csv")))) {
    if (row[2] == "-2") {
      EXPECT_EQ(row[3], "ok");
      continue;
    }
    if (row[3] != "rejected") continue;
    ++rejected;
    EXPECT_NE(row.back().find("key 'joints.2': the drawn q2 = -"), std::string::npos) << row.back();
    EXPECT_NE(row.back().find("(joints.2.min = 0, the start drawn under -2)"), std::string::npos) << row.back();
  }
  EXPECT_GT(rejected, 0);
  EXPECT_NE(c.err.find("rejected: A 0 of 10, B " + std::to_string(rejected) + " of 10"), std::string::npos) << c.err;

  const RunResult again = run_binary(kBin, {"sweep-compare", path("c.csv"), path("c.csv")});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("is a --compare sweep of joints.2.min"), std::string::npos) << again.err;
  for (const std::string bad : {"controller.rho_switch=3.5", "controller.rho_switch=3.5,3.5", "joints.2.q0=0,1",
                                "controller.rho_switch=3.5,9"}) {
    const RunResult r = sweep({"--samples", "2", "--compare", bad}, "bad.csv");
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("option '--compare " + bad + "'"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(path("bad.csv")));
}

// The width and height a PNG file's IHDR gives.
std::pair<unsigned, unsigned> png_size(const std::string& bytes) {
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  if (bytes.size() < 24 || bytes.substr(1, 3) != "PNG") return {0, 0};
  return {be32(16), be32(20)};
}

// --plot draws each pair's chart: FILE for two values, FILE-j for more;
// sweep-compare --plot the same chart; a plain sweep has nothing to draw.
TEST_F(SweepCommandTest, ComparePlotsEachPair) {
  const std::vector<std::string> base = {"--samples", "6", "--duration", "8"};
  ASSERT_EQ(sweep(cat(base, {"--compare", "controller.k_e=1,2", "--plot", path("two.png")}), "two.csv").exit_code, 0);
  EXPECT_EQ(png_size(read_file(path("two.png"))), std::make_pair(1100u, 440u));
  const RunResult three = sweep(cat(base, {"--compare", "controller.k_e=1,2,3", "--plot", path("p.png")}), "3.csv");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_EQ(png_size(read_file(path("p-1.png"))), std::make_pair(1100u, 440u));
  EXPECT_EQ(png_size(read_file(path("p-2.png"))), std::make_pair(1100u, 440u));
  EXPECT_FALSE(fs::exists(path("p.png")));
  EXPECT_NE(three.err.find("B: controller.k_e = 3"), std::string::npos) << three.err;

  ASSERT_EQ(sweep(base, "a.csv").exit_code, 0);
  ASSERT_EQ(sweep(cat(base, {"--set", "controller.k_e=2"}), "b.csv").exit_code, 0);
  const RunResult pair = run_binary(kBin, {"sweep-compare", path("a.csv"), path("b.csv"), "--plot", path("pair.png")});
  ASSERT_EQ(pair.exit_code, 0) << pair.err;
  EXPECT_EQ(png_size(read_file(path("pair.png"))), std::make_pair(1100u, 440u));

  const RunResult plain = sweep(cat(base, {"--plot", path("plain.png")}), "plain.csv");
  EXPECT_EQ(plain.exit_code, 2);
  EXPECT_NE(plain.err.find("draws the comparison of a --compare sweep"), std::string::npos) << plain.err;
  EXPECT_FALSE(fs::exists(path("plain.png")));
  EXPECT_FALSE(fs::exists(path("plain.csv")));
}

TEST_F(SweepCommandTest, MergeRefusesShardsThatDoNotFit) {
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(sweep(cat(kArgs, {"--shard", std::to_string(i) + "/3"}), "s" + std::to_string(i) + ".csv").exit_code, 0);
  }
  std::vector<std::string> other = kArgs;
  other[5] = "6";  // --seed 6
  ASSERT_EQ(sweep(cat(other, {"--shard", "2/3"}), "other.csv").exit_code, 0);
  const std::string s2 = read_file(path("s2.csv"));
  write_file(path("cut.csv"), s2.substr(0, s2.size() - 10));

  struct Case {
    std::vector<std::string> shards;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{{{"s0.csv", "s2.csv"}, "missing: 4, 5, 6, 7"},
                                         {{"s0.csv", "s1.csv", "s1.csv", "s2.csv"}, "is also in"},
                                         {{"s0.csv", "s1.csv", "other.csv"}, "another sweep"},
                                         {{"s0.csv", "s1.csv", "cut.csv"}, "complete line"},
                                         {{"s0.csv", "s1.csv", "nothere.csv"}, "cannot be read"}}) {
    std::vector<std::string> args = {"sweep-merge", path("m.csv")};
    for (const std::string& s : c.shards) args.push_back(path(s));
    const RunResult r = run_binary(kBin, args);
    EXPECT_EQ(r.exit_code, 2) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1 + (c.says == "another sweep" ? 2 : 0)) << r.err;
    EXPECT_FALSE(fs::exists(path("m.csv")));
  }
}

// The sweep runs without the Box2D world or a trace; run --sample I has
// both (props_walls has props and walls), and gives the same row.
TEST_F(SweepCommandTest, RunSampleReplaysARowWithTheWorldAndATrace) {
  const std::vector<std::string> args = {
      "props_walls", "--samples", "4", "--duration", "8", "--seed", "9", "--vary", "controller.rho_switch=3.5:4.2"};
  ASSERT_EQ(sweep(args, "s.csv").exit_code, 0);
  const std::vector<std::string> rows = without_wall(read_file(path("s.csv")));
  ASSERT_EQ(rows.size(), 7u);
  for (const int i : {1, 3}) {
    const std::string trace = path("trace" + std::to_string(i) + ".csv");
    const RunResult r = run_binary(
        kBin, cat(cat({"run"}, args), {"--sample", std::to_string(i), "--trace", trace, "--summary", "csv"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> replay = without_wall(r.out);
    ASSERT_EQ(replay.size(), 2u) << r.out;
    EXPECT_EQ(replay[0], rows[2]);      // the columns
    EXPECT_EQ(replay[1], rows[3 + i]);  // the row
    // The trace ends where the row says: its last EE-to-reference distance
    // is the row's final error, its first q the drawn q0.
    const auto names = study::split_csv(rows[2]);
    const auto fields = study::split_csv(rows[3 + i]);
    const auto col = [&](const std::vector<std::string>& n, const std::vector<std::string>& f,
                         const std::string& name) {
      return std::stod(f[std::find(n.begin(), n.end(), name) - n.begin()]);
    };
    std::istringstream lines(read_file(trace));
    std::string header, first, line, last;
    std::getline(lines, header);
    std::getline(lines, first);
    while (std::getline(lines, line)) last = line;
    const auto tn = study::split_csv(header);
    const auto tf = study::split_csv(first), tl = study::split_csv(last);
    EXPECT_NEAR(col(tn, tf, "q2"), col(names, fields, "q0_2"), 1e-9);
    EXPECT_NEAR(col(tn, tf, "theta"), col(names, fields, "theta0"), 1e-9);
    const double err =
        std::hypot(col(tn, tl, "ee_x") - col(tn, tl, "ref_x"), col(tn, tl, "ee_y") - col(tn, tl, "ref_y"));
    EXPECT_NEAR(err, col(names, fields, "final_error"), 1e-8 + 1e-6 * err);
  }
}

// The fields of each data row of a results file (or of run --sample's
// --summary csv), with the named columns blanked.
std::vector<std::vector<std::string>> rows_without(const std::string& text, const std::vector<std::string>& blank) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("index,", 0) == 0) {
      names = study::split_csv(line);
      continue;
    }
    std::vector<std::string> fields = study::split_csv(line);
    for (std::size_t k = 0; k < names.size() && k < fields.size(); ++k) {
      if (std::find(blank.begin(), blank.end(), names[k]) != blank.end()) fields[k] = "-";
    }
    rows.push_back(fields);
  }
  return rows;
}

// The steps column of each data row.
std::vector<long> steps_of(const std::string& text) {
  std::vector<long> steps;
  std::istringstream in(text);
  std::string line;
  long at = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = study::split_csv(line);
    if (line.rfind("index,", 0) == 0) {
      at = std::find(fields.begin(), fields.end(), "steps") - fields.begin();
    } else if (at >= 0 && static_cast<std::size_t>(at) < fields.size()) {
      steps.push_back(std::stol(fields[static_cast<std::size_t>(at)]));
    }
  }
  return steps;
}

// A sample that settles stops early in the sweep (steps smaller), and its
// row is otherwise the one --no-early-stop gives, which is today's row in
// full: run --sample, which always runs to the end, gives it back.
TEST_F(SweepCommandTest, EarlyStopChangesOnlyStepsAndNoEarlyStopRunsToTheEnd) {
  // k_e = 4 and near targets: samples 1 to 3 of seed 3 settle before 12 s.
  const std::vector<std::string> args = {"paper_3r", "--samples", "4",     "--duration",       "12",
                                         "--seed",   "3",         "--set", "controller.k_e=4", "--target-radius",
                                         "2"};
  ASSERT_EQ(sweep(args, "early.csv").exit_code, 0);
  ASSERT_EQ(sweep(cat(args, {"--no-early-stop"}), "full.csv").exit_code, 0);
  const std::string early = read_file(path("early.csv")), full = read_file(path("full.csv"));
  const std::vector<long> early_steps = steps_of(early), full_steps = steps_of(full);
  ASSERT_EQ(early_steps.size(), 4u);
  ASSERT_EQ(full_steps.size(), 4u);
  int stopped = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(full_steps[i], 12000) << "row " << i;
    EXPECT_LE(early_steps[i], 12000) << "row " << i;
    stopped += early_steps[i] < 12000;
  }
  EXPECT_GE(stopped, 2);
  EXPECT_EQ(rows_without(early, {"steps", "wall_s"}), rows_without(full, {"steps", "wall_s"}));
  // The identity and shard lines do not name early stop: shards and resumes
  // may mix the two, whose rows differ in steps only.
  EXPECT_EQ(without_wall(early)[0], without_wall(full)[0]);
  for (const int i : {1, 2}) {
    const RunResult r = run_binary(kBin, cat(cat({"run"}, args), {"--sample", std::to_string(i), "--summary", "csv"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto replay = rows_without(r.out, {"wall_s"});
    ASSERT_EQ(replay.size(), 1u) << r.out;
    EXPECT_EQ(replay[0], rows_without(full, {"wall_s"})[static_cast<std::size_t>(i)]);
    EXPECT_EQ(rows_without(r.out, {"steps", "wall_s"})[0],
              rows_without(early, {"steps", "wall_s"})[static_cast<std::size_t>(i)]);
  }
}

// A transport's sweep draws each robot's joints and heading and places its
// platform so that the EE starts on its grasp point; run --sample I gives
// row I again, and its trace starts from the drawn values.
TEST_F(SweepCommandTest, ACooperativeSweepRowIsReplayedByRunSample) {
  const std::vector<std::string> args = {"coop_bar",   "--samples", "5",
                                         "--duration", "3",         "--seed",
                                         "4",          "--vary",    "robots.1.controller.rho_switch=3.5:4.2"};
  ASSERT_EQ(sweep(args, "c.csv").exit_code, 0);
  const std::vector<std::string> rows = without_wall(read_file(path("c.csv")));
  ASSERT_EQ(rows.size(), 8u);
  const auto names = study::split_csv(rows[2]);
  for (const char* column : {"r0.q0_1", "r1.theta0", "r1.x0", "converged", "r0.intervals_m", "r1.viol_rho",
                             "viol_eps_e", "path_s", "max_grasp_stretch", "max_object_error"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), column), names.end()) << column << " in " << rows[2];
  }
  const auto col = [](const std::vector<std::string>& n, const std::vector<std::string>& f, const std::string& name) {
    const auto at = std::find(n.begin(), n.end(), name);
    EXPECT_NE(at, n.end()) << name;
    return at == n.end() ? NAN : std::stod(f[static_cast<std::size_t>(at - n.begin())]);
  };
  for (const int i : {0, 4}) {
    const std::string trace = path("ctrace" + std::to_string(i) + ".csv");
    const RunResult r = run_binary(
        kBin, cat(cat({"run"}, args), {"--sample", std::to_string(i), "--trace", trace, "--summary", "csv"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> replay = without_wall(r.out);
    ASSERT_EQ(replay.size(), 2u) << r.out;
    EXPECT_EQ(replay[0], rows[2]);
    EXPECT_EQ(replay[1], rows[3 + i]);
    const auto fields = study::split_csv(rows[3 + i]);
    std::istringstream lines(read_file(trace));
    std::string header, first;
    std::getline(lines, header);
    std::getline(lines, first);
    const auto tn = study::split_csv(header), tf = study::split_csv(first);
    for (const std::string robot : {"r0.", "r1."}) {
      EXPECT_NEAR(col(tn, tf, robot + "q3"), col(names, fields, robot + "q0_3"), 1e-8) << robot;
      EXPECT_NEAR(col(tn, tf, robot + "theta"), col(names, fields, robot + "theta0"), 1e-8) << robot;
      EXPECT_NEAR(col(tn, tf, robot + "x"), col(names, fields, robot + "x0"), 1e-8) << robot;
      // The EE starts on its reference, the grasp point.
      EXPECT_NEAR(col(tn, tf, robot + "ee_x"), col(tn, tf, robot + "ref_x"), 1e-8) << robot;
      EXPECT_NEAR(col(tn, tf, robot + "ee_y"), col(tn, tf, robot + "ref_y"), 1e-8) << robot;
    }
  }
  // The drawn starts differ between samples.
  EXPECT_NE(study::split_csv(rows[3])[2], study::split_csv(rows[4])[2]);
  // A grasp point or the object's start can be varied: the draw puts every
  // EE on its grasp point, so the file's own platforms do not matter.
  const RunResult g =
      run_binary(kBin, {"sweep", "coop_bar", "--samples", "3", "--duration", "0.5", "--vary",
                        "robots.0.grasp.0=-0.65:-0.55", "--set", "object_path.poses.0.0=0.05", "--out", path("g.csv")});
  ASSERT_EQ(g.exit_code, 0) << g.err;
  for (const std::string& row : without_wall(read_file(path("g.csv")))) {
    EXPECT_EQ(row.find("rejected"), std::string::npos) << row;
  }
}

TEST_F(SweepCommandTest, ResumeAfterAKillGivesTheSameFile) {
  // 400 samples take about a second: enough that a loaded machine cannot
  // finish the sweep between seeing 3 rows and the kill.
  const std::vector<std::string> args = {"sweep",  "--samples", "400",       "--duration", "20",
                                         "--seed", "2",         "--threads", "1"};
  ASSERT_EQ(run_binary(kBin, cat(args, {"--out", path("ref.csv")})).exit_code, 0);
  {
    Child child(cat(args, {"--out", path("r.csv")}), path("err.txt"));
    ASSERT_GT(child.pid, 0);
    ASSERT_TRUE(wait_for_rows(path("r.csv.partial"), 3));
    kill(child.pid, SIGKILL);
    child.wait(10);
  }
  ASSERT_FALSE(fs::exists(path("r.csv"))) << "the sweep finished before it was killed";
  const size_t kept = data_rows(read_file(path("r.csv.partial")));
  EXPECT_LT(kept, 400u);
  const RunResult r = run_binary(kBin, cat(cat(args, {"--out", path("r.csv")}), {"--resume", "--threads", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
  EXPECT_EQ(without_wall(read_file(path("r.csv"))), without_wall(read_file(path("ref.csv"))));
  EXPECT_FALSE(fs::exists(path("r.csv.partial")));
}

// Ctrl-C (SIGINT) stops the sweep with its rows kept: exit 130, a line
// that says how many rows are in OUT.partial and that --resume continues,
// and the resumed file is the uninterrupted one. The sweep is long (no early
// stop), so that it cannot end between the rows seen and the signal.
TEST_F(SweepCommandTest, CtrlCSaysWhatWasWrittenAndHowToResume) {
  const std::vector<std::string> args = {"sweep",  "--samples", "3000",      "--duration", "20",
                                         "--seed", "4",         "--threads", "1",          "--no-early-stop"};
  Child child(cat(args, {"--out", path("c.csv")}), path("err.txt"));
  ASSERT_GT(child.pid, 0);
  ASSERT_TRUE(wait_for_rows(path("c.csv.partial"), 3));
  kill(child.pid, SIGINT);
  EXPECT_EQ(child.wait(30), 130);
  const std::string err = read_file(path("err.txt"));
  const size_t kept = data_rows(read_file(path("c.csv.partial")));
  ASSERT_GE(kept, 3u);
  ASSERT_LT(kept, 3000u) << "the sweep finished before the signal";
  EXPECT_NE(err.find("sweep: stopped by Ctrl-C: " + std::to_string(kept) + " of 3000 rows are in " + path("c.csv") +
                     ".partial (indices 0 to " + std::to_string(kept - 1) +
                     "); the same command with --resume continues from row " + std::to_string(kept)),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(path("c.csv")));
}

TEST_F(SweepCommandTest, ResumeDropsAnIncompleteLineAndChecksTheArguments) {
  ASSERT_EQ(sweep(kArgs, "ref.csv").exit_code, 0);
  const std::string ref = read_file(path("ref.csv"));
  // The header, five rows and half of the sixth.
  size_t cut = 0;
  for (int line = 0; line < 3 + 5; ++line) cut = ref.find('\n', cut) + 1;
  const std::string partial = ref.substr(0, cut + 40);
  write_file(path("r.csv.partial"), partial);

  const RunResult plain = sweep(kArgs, "r.csv");
  EXPECT_EQ(plain.exit_code, 2);
  EXPECT_NE(plain.err.find("--resume"), std::string::npos) << plain.err;
  std::vector<std::string> other = kArgs;
  other[1] = "13";  // --samples 13: another sweep
  const RunResult wrong = sweep(cat(other, {"--resume"}), "r.csv");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("different sweep"), std::string::npos) << wrong.err;
  EXPECT_EQ(read_file(path("r.csv.partial")), partial) << "a refused resume must not touch the file";

  const RunResult r = sweep(cat(kArgs, {"--resume"}), "r.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("at row 5 (5 rows kept)"), std::string::npos) << r.err;
  EXPECT_EQ(without_wall(read_file(path("r.csv"))), without_wall(ref));
  // Rows 0-4 were not run again: their wall times are those on disk.
  EXPECT_EQ(read_file(path("r.csv")).substr(0, cut), ref.substr(0, cut));
}

// A full disk: the child may write at most 2 KB per file (RLIMIT_FSIZE) and
// ignores SIGXFSZ, so the write fails with EFBIG, as root too.
TEST_F(SweepCommandTest, FullDiskEndsWithExit2AndResumes) {
  ASSERT_EQ(sweep(kArgs, "ref.csv").exit_code, 0);
  std::vector<std::string> limited = {"-c", "trap '' XFSZ; ulimit -f 4; exec \"$0\" \"$@\"", kBin, "sweep"};
  const RunResult r = run_binary("/bin/sh", cat(cat(limited, kArgs), {"--out", path("r.csv")}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("writing '" + path("r.csv.partial") + "' failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("r.csv"))) << "no half-written results file";
  EXPECT_LE(fs::file_size(path("r.csv.partial")), 2048u);

  const RunResult resumed = sweep(cat(kArgs, {"--resume"}), "r.csv");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(without_wall(read_file(path("r.csv"))), without_wall(read_file(path("ref.csv"))));
}

// The output directory is replaced by a file while the sweep runs (chmod
// would not stop root): the sweep stops with exit 2 at the next row.
TEST_F(SweepCommandTest, ReplacedOutputDirectoryEndsWithExit2) {
  fs::create_directory(path("out"));
  Child child({"sweep", "--samples", "100000", "--duration", "1", "--threads", "1", "--out", path("out/r.csv")},
              path("err.txt"));
  ASSERT_GT(child.pid, 0);
  ASSERT_TRUE(wait_for_rows(path("out/r.csv.partial"), 1));
  fs::rename(path("out"), path("gone"));
  write_file(path("out"), "not a directory\n");
  EXPECT_EQ(child.wait(60), 2);
  const std::string err = read_file(path("err.txt"));
  EXPECT_NE(err.find("is no longer there"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path("gone/r.csv")));
}

TEST_F(SweepCommandTest, BadArgumentsExit2NamingTheRule) {
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::string out = path("bad.csv");
  const std::vector<Case> cases = {
      {{"sweep", "--out", out}, "--samples"},
      {{"sweep", "--samples", "3"}, "--out"},
      {{"sweep", "--samples", "0", "--out", out}, "'--samples 0': expected a whole number >= 1"},
      {{"sweep", "--samples", "3", "--shard", "3/3", "--out", out}, "0 <= I < M"},
      {{"sweep", "--samples", "3", "--shard", "x", "--out", out}, "--shard x"},
      {{"sweep", "--samples", "3", "--threads", "-1", "--out", out}, "--threads -1"},
      {{"sweep", "--samples", "3", "--seed", "-1", "--out", out}, "--seed -1"},
      {{"sweep", "--samples", "3", "--vary", "controller.k_e=2:1", "--out", out}, "LO must be <= HI"},
      {{"sweep", "--samples", "3", "--vary", "joints.2.q0=0:1", "--out", out}, "draws the initial joints"},
      {{"sweep", "--samples", "3", "--set", "target.x=1", "--out", out}, "draws the initial joints"},
      {{"sweep", "--samples", "3", "--vary", "controller.rho_swich=3:4", "--out", out}, "rho_swich"},
      {{"sweep", "--samples", "3", "--margin", "2.5", "--out", out}, "half its range"},
      {{"sweep", "--samples", "3", "--out", dir_}, "not a regular file"},
      {{"sweep", "--samples", "3", "--out", path("no/such/dir/x.csv")}, "cannot write"},
      {{"run", "--seed", "3"}, "needs --sample"},
      {{"run", "--sample", "5", "--samples", "3"}, "indices 0 to 2"},
      {{"run", "--summary", "csv"}, "csv, with --sample"},
      {{"sweep-merge", out}, "usage"},
      {{"sweep", "--samples", "99999999999999999999", "--out", out}, "fits in 64 bits"},
      {{"sweep", "coop_bar", "--samples", "3", "--set", "robots.1.platform.x=1", "--out", out},
       "in a transport, each robot's joints, heading and platform"},
      {{"sweep", "coop_bar", "--samples", "3", "--vary", "robots.0.joints.3.q0=0:1", "--out", out},
       "draws the initial joints"},
      {{"sweep", "obstacle_push", "--samples", "3", "--out", out}, "[push]: a sweep draws"},
      {{"sweep", "--samples", "3", "--duration", "60", "--vary", "sim.dt=1e-9:1e-3", "--out", out},
       "more than 1e10 steps (duration 60.0 s at sim.dt 1e-09 s)"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_binary(kBin, c.args);
    EXPECT_EQ(r.exit_code, 2) << c.says << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << "'" << c.says << "' not in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".partial"));
  }
  // A rejected sample (rho' drawn at 5.7 >= rho = 5) replays as the same rejection.
  const RunResult rejected = run_binary(kBin, {"run", "--sample", "0", "--vary", "controller.rho_switch=3:6"});
  EXPECT_EQ(rejected.exit_code, 2) << rejected.err;
  EXPECT_NE(rejected.err.find("sample 0 is rejected by the sweep: --vary controller.rho_switch=5.6"), std::string::npos)
      << rejected.err;
  EXPECT_NE(rejected.err.find("rho' < rho"), std::string::npos) << rejected.err;
}

}  // namespace
}  // namespace mm

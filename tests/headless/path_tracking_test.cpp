// The summary's tracking figures (track_max_e, track_rms_e, track_steps_e)
// against the same figures computed here from the trace of the same run:
// over the rows in mode e whose reference still moves (it is not yet the
// final, resting one), from the first such row within sim.tolerance on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_binary.hpp"

namespace {

namespace fs = std::filesystem;

struct Row {
  std::string mode;
  double ee_x, ee_y, ref_x, ref_y;
};

std::vector<Row> read_trace(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, size_t> col;
  {
    std::stringstream h(line);
    std::string name;
    for (size_t i = 0; std::getline(h, name, ','); ++i) col[name] = i;
  }
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) f.push_back(cell);
    rows.push_back({f.at(col.at("mode")), std::stod(f.at(col.at("ee_x"))), std::stod(f.at(col.at("ee_y"))),
                    std::stod(f.at(col.at("ref_x"))), std::stod(f.at(col.at("ref_y")))});
  }
  return rows;
}

double json_number(const std::string& text, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)"))) {
    ADD_FAILURE() << "no " << key << " in " << text;
    return NAN;
  }
  return std::stod(m[1].str());
}

void check_tracking(const std::string& scenario) {
  const fs::path trace =
      fs::temp_directory_path() / ("path_tracking_test." + std::to_string(::getpid()) + "." + scenario + ".csv");
  const mm::test::RunResult r =
      mm::test::run_binary(MMSIM_HEADLESS_BIN, {"run", scenario, "--trace", trace.string(), "--summary", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = read_trace(trace);
  fs::remove(trace);
  ASSERT_GT(rows.size(), 1000u);
  const Row& last = rows.back();
  const double tolerance = 0.001;  // sim.tolerance of both path scenarios
  bool reached = false;
  long n = 0;
  double worst = 0.0, sum_sq = 0.0;
  for (const Row& row : rows) {
    const bool moving = row.ref_x != last.ref_x || row.ref_y != last.ref_y;
    if (row.mode != "e" || !moving) continue;
    const double err = std::hypot(row.ee_x - row.ref_x, row.ee_y - row.ref_y);
    if (err <= tolerance) reached = true;
    if (!reached) continue;
    ++n;
    worst = std::max(worst, err);
    sum_sq += err * err;
  }
  ASSERT_GT(n, 1000) << scenario;
  // The trace has 10 significant digits, so one row may differ in whether
  // its reference counts as moving or its error as within tolerance.
  EXPECT_NEAR(json_number(r.out, "track_steps_e"), static_cast<double>(n), 2.0) << scenario;
  EXPECT_NEAR(json_number(r.out, "track_max_e"), worst, 1e-8) << scenario;
  EXPECT_NEAR(json_number(r.out, "track_rms_e"), std::sqrt(sum_sq / n), 1e-6 * worst) << scenario;
  EXPECT_NE(r.out.find("\"converged\": true"), std::string::npos) << r.out;
}

TEST(PathTracking, CircleSummaryMatchesTheTrace) { check_tracking("path_circle"); }
TEST(PathTracking, Figure8SummaryMatchesTheTrace) { check_tracking("path_figure8"); }

// A set-point has no moving reference: the figures are null, 0 steps.
TEST(PathTracking, SetPointHasNoTrackingFigures) {
  const mm::test::RunResult r = mm::test::run_binary(MMSIM_HEADLESS_BIN, {"run", "paper_3r", "--summary", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"track_max_e\": null"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"track_steps_e\": 0"), std::string::npos) << r.out;
}

}  // namespace

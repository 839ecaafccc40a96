// The results table (src/core/sim/result_fields.hpp) is what the summaries
// and the sweep's CSV write: each field is written once, in the table's
// order, and carries the value of the summary member it names, read here
// from the member itself, not through the table.
#include "core/sim/result_fields.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/io/run_loader.hpp"
#include "core/sim/summary_format.hpp"
#include "core/study/sweep_csv.hpp"

namespace mm {
namespace {

RunSummary run_for(const std::string& scenario, long steps) {
  Run run(load_run_arg(scenario));
  RunMonitor monitor(run);
  monitor.observe(run);
  for (long k = 0; k < steps; ++k) {
    run.step();
    monitor.observe(run);
  }
  return monitor.summary();
}

// The number after "\"key\": " in json, from position `from` on.
double json_value(const std::string& json, const std::string& key, std::size_t from = 0) {
  std::string quoted(1, '"');
  quoted += key;
  quoted += "\": ";
  const std::size_t at = json.find(quoted, from);
  EXPECT_NE(at, std::string::npos) << key << " not in " << json;
  if (at == std::string::npos) return std::nan("");
  const char* p = json.c_str() + at + key.size() + 4;
  if (std::string_view(p).starts_with("null")) return std::nan("");
  if (std::string_view(p).starts_with("true")) return 1;
  if (std::string_view(p).starts_with("false")) return 0;
  return std::strtod(p, nullptr);
}

void expect_same(double written, double member, const std::string& what) {
  if (std::isnan(member)) {
    EXPECT_TRUE(std::isnan(written)) << what;
  } else {
    EXPECT_NEAR(written, member, 1e-9 * std::max(1.0, std::abs(member))) << what;
  }
}

// paper_3r for 6 s: e, m, p and back, so every per-mode count is > 0.
const RunSummary& paper_run() {
  static const RunSummary s = run_for("paper_3r", 6000);
  return s;
}

TEST(ResultFields, TheJsonSummaryWritesEachRobotFieldOnceInTableOrder) {
  const std::string j = robot_summary_json(paper_run().robots.front());
  std::size_t last = 0;
  for (const RobotResultField& f : robot_result_fields()) {
    std::string key(1, '"');
    key += f.name;
    key += "\": ";
    const std::size_t at = j.find(key);
    if (!(f.outputs & kJson)) {
      EXPECT_EQ(at, std::string::npos) << f.name << " is not a JSON field";
      continue;
    }
    ASSERT_NE(at, std::string::npos) << f.name;
    EXPECT_EQ(j.find(key, at + 1), std::string::npos) << f.name << " twice";
    EXPECT_GE(at, last) << f.name << " out of order";
    last = at;
  }
}

TEST(ResultFields, TheJsonValuesAreTheSummaryMembers) {
  const RobotSummary& s = paper_run().robots.front();
  ASSERT_GT(s.intervals[static_cast<int>(Mode::P)], 0) << "the run should reach p";
  const std::string j = robot_summary_json(s);
  expect_same(json_value(j, "converged"), s.converged, "converged");
  expect_same(json_value(j, "t_converged"), s.t_converged, "t_converged");
  expect_same(json_value(j, "final_error"), s.final_error, "final_error");
  expect_same(json_value(j, "max_jpinv_e"), s.max_jpinv_e, "max_jpinv_e");
  expect_same(json_value(j, "min_d_feas"), s.min_d_feas, "min_d_feas");
  expect_same(json_value(j, "max_ee_drift_mp"), s.max_ee_drift_mp, "max_ee_drift_mp");
  expect_same(json_value(j, "steps"), static_cast<double>(s.steps), "steps");
  const std::size_t intervals = j.find("\"intervals\": {");
  ASSERT_NE(intervals, std::string::npos);
  for (const ModeInfo& m : kModeTable) {
    expect_same(json_value(j, std::string(1, m.letter), intervals), s.intervals[static_cast<int>(m.mode)],
                std::string("intervals ") + m.letter);
  }
}

TEST(ResultFields, EveryTextLineHasOnePlaceForItsValue) {
  const auto one_place = [](const char* pattern) {
    const std::string p = pattern;
    const std::size_t at = p.find("{}");
    return at != std::string::npos && p.find("{}", at + 1) == std::string::npos;
  };
  for (const RobotResultField& f : robot_result_fields()) {
    EXPECT_TRUE(!f.text || one_place(f.text)) << f.name;
    EXPECT_TRUE(!f.block || one_place(f.block)) << f.name;
  }
  for (const RunResultField& f : run_result_fields()) {
    EXPECT_TRUE(!f.text || one_place(f.text)) << f.name;
    EXPECT_EQ(f.block, nullptr) << f.name << ": the run has no robot block";
  }
}

// The text summary holds each pattern's line with the member's value.
TEST(ResultFields, TheTextSummaryHoldsEachLineWithItsValue) {
  const RobotSummary& s = paper_run().robots.front();
  const std::string text = robot_summary_text(s);
  std::ostringstream v;
  v.precision(6);
  v << s.max_jpinv_e;
  EXPECT_NE(text.find("max ||J^+|| in e " + v.str() + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("steps            " + std::to_string(s.steps) + "\n"), std::string::npos) << text;
  for (const RobotResultField& f : robot_result_fields()) {
    if (!f.text || f.line) continue;
    const std::string label = std::string(f.text).substr(0, std::string(f.text).find("{}"));
    EXPECT_NE(text.find("\n" + label), std::string::npos) << f.name << " not in\n" << text;
  }
}

// A CSV row carries the members under the table's columns.
TEST(ResultFields, TheCsvColumnsCarryTheSummaryMembers) {
  study::SampleResult r;
  r.summary = paper_run();
  study::RobotDraw d;
  d.n = 3;
  d.q0 = VecQ::Zero(3);
  r.robots = {d};
  study::CsvLayout layout;
  layout.joints = {3};
  const std::vector<std::string> header = study::split_csv(study::csv_header(layout));
  const std::vector<std::string> row = study::split_csv(study::csv_row(r, layout));
  ASSERT_EQ(header.size(), row.size());
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return std::strtod(row[i].c_str(), nullptr);
    }
    ADD_FAILURE() << "no column " << name;
    return std::nan("");
  };
  const RobotSummary& s = r.summary.robots.front();
  expect_same(column("max_jpinv_e"), s.max_jpinv_e, "max_jpinv_e");
  expect_same(column("min_d_feas"), s.min_d_feas, "min_d_feas");
  expect_same(column("final_error"), s.final_error, "final_error");
  expect_same(column("steps"), static_cast<double>(s.steps), "steps");
  for (const ModeInfo& m : kModeTable) {
    expect_same(column(std::string("intervals_") + m.letter), s.intervals[static_cast<int>(m.mode)], m.name);
  }
  for (const GuaranteeInfo& g : kGuaranteeTable) {
    if (g.column) expect_same(column(std::string("viol_") + g.column), s.broke(g.guarantee), g.name);
  }
  // Every kCsv field has its columns, and no other field has one.
  for (const RobotResultField& f : robot_result_fields()) {
    for (const std::string& c : result_columns(f.name, f.kind)) {
      const bool there = std::find(header.begin(), header.end(), c) != header.end();
      EXPECT_EQ(there, (f.outputs & kCsv) != 0) << c;
    }
  }
}

// A transport: the run's fields, its object's, and each robot's in order.
TEST(ResultFields, ATransportWritesTheRunTheObjectAndEachRobot) {
  const RunSummary s = run_for("coop_bar", 500);
  ASSERT_TRUE(s.transport.has_value());
  ASSERT_EQ(s.robots.size(), 2u);
  const std::string j = summary_json(s);
  expect_same(json_value(j, "path_s"), s.transport->path_s, "path_s");
  expect_same(json_value(j, "max_grasp_stretch"), s.transport->max_grasp_stretch, "max_grasp_stretch");
  expect_same(json_value(j, "max_object_heading_error"), s.transport->max_object_heading_error, "heading");
  const std::size_t robots = j.find("\"robots\": [");
  ASSERT_NE(robots, std::string::npos);
  const std::size_t second = j.find("{\"ok\"", j.find("{\"ok\"", robots) + 1);
  ASSERT_NE(second, std::string::npos);
  expect_same(json_value(j, "max_jpinv_e", second), s.robots[1].max_jpinv_e, "robot 1 max_jpinv_e");
  const std::string text = summary_text(s);
  EXPECT_NE(text.find("robot 1:\n  converged      "), std::string::npos) << text;

  study::CsvLayout layout;
  layout.joints = {3, 3};
  layout.transport = true;
  const std::vector<std::string> header = study::split_csv(study::csv_header(layout));
  for (const char* c : {"r0.intervals_e", "r1.viol_ee_hold", "viol_rho", "path_s", "max_object_error"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), c), header.end()) << c;
  }
}

// The sweep summary's words for the EE hold name the monitor's tolerance.
TEST(ResultFields, TheEeHoldBreachNamesTheTolerance) {
  std::ostringstream tol;
  tol.precision(4);
  tol << kEeHoldTolerance;
  EXPECT_NE(std::string(kGuaranteeTable[static_cast<int>(Guarantee::EeHold)].breach).find("> " + tol.str() + " m"),
            std::string::npos);
}

}  // namespace
}  // namespace mm

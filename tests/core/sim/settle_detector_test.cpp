// A sweep's early stop (study/settle_detector.hpp) on shipped scenarios: a
// sample stopped once settled gives the row it gives when run to its end,
// every column but steps and wall_s compared as text; enough samples do
// stop early that the comparison means something; and without early stop
// every sample runs all its steps, as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/sim/settle_detector.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_runner.hpp"
#include "support/sanitizer.hpp"

namespace mm::study {
namespace {

struct Case {
  std::string scenario;
  std::vector<Override> sets;
  std::vector<std::string> varies;
  double duration;  // [s]
  double target_radius;
  int samples;  // in the normal build (a fifth under the sanitizers)
};

// Shipped scenarios, with settings that make many samples settle well
// inside their duration: k_e = 4 (the error falls to its last bit four
// times sooner), targets within 2 m; the PR arm has a prismatic joint; and
// coop_bar as it is, a path whose end must be reached (its object path
// ends after about 25 s; samples settle from 43 s on). The sweep replaces
// a single robot's path by a drawn target, so the object path is the one
// path a sweep follows. 120 + 60 + 20 = 200 samples.
std::vector<Case> cases() {
  return {
      {"paper_3r", {{"controller.k_e", "4"}}, {"controller.rho_switch=3.5:4.2"}, 12.0, 2.0, 120},
      {"pr_arm", {{"controller.k_e", "4"}}, {}, 12.0, 2.0, 60},
      {"coop_bar", {}, {}, 60.0, 4.0, 20},
  };
}

SweepSpec spec_of(const Case& c, bool early_stop) {
  SweepSpec spec;
  spec.scenario_arg = c.scenario;
  spec.sets = c.sets;
  for (const std::string& v : c.varies) spec.varies.push_back(parse_vary(v));
  spec.seed = 3;
  spec.samples = testing::study_samples(c.samples);
  spec.duration = c.duration;
  spec.draw.target_radius = c.target_radius;
  spec.early_stop = early_stop;
  return spec;
}

struct Rows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // the fields of each row, in index order
};

Rows sweep_rows(const SweepSpec& spec) {
  const RunSpec base = load_sweep_base(spec);
  std::vector<std::string> keys;
  for (const VaryRange& v : spec.varies) keys.push_back(v.key);
  const CsvLayout layout = csv_layout(keys, base);
  Rows out;
  out.header = split_csv(csv_header(layout));
  RunnerHooks hooks;
  hooks.on_result = [&](const SampleResult& r) { out.rows.push_back(split_csv(csv_row(r, layout))); };
  run_range(spec, base, {0, spec.samples}, 2, hooks);
  return out;
}

std::size_t column(const Rows& r, const std::string& name) {
  const auto at = std::find(r.header.begin(), r.header.end(), name);
  EXPECT_NE(at, r.header.end()) << name;
  return static_cast<std::size_t>(at - r.header.begin());
}

TEST(SettleDetector, EarlyStopChangesNoColumnButStepsAndWallTime) {
  long compared = 0, stopped_in_all = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.scenario);
    const Rows early = sweep_rows(spec_of(c, true));
    const Rows full = sweep_rows(spec_of(c, false));
    ASSERT_EQ(early.header, full.header);
    ASSERT_EQ(early.rows.size(), static_cast<std::size_t>(testing::study_samples(c.samples)));
    ASSERT_EQ(full.rows.size(), early.rows.size());
    const std::size_t steps = column(full, "steps"), wall = column(full, "wall_s");
    const long all_steps = std::lround(c.duration / 0.001);  // sim.dt of every case
    long stopped = 0;
    for (std::size_t i = 0; i < full.rows.size(); ++i) {
      const std::vector<std::string>& e = early.rows[i];
      const std::vector<std::string>& f = full.rows[i];
      ASSERT_EQ(e.size(), f.size());
      EXPECT_EQ(f[1], "ok") << "row " << i;
      for (std::size_t k = 0; k < f.size(); ++k) {
        if (k == steps || k == wall) continue;
        EXPECT_EQ(e[k], f[k]) << "row " << i << ", column " << full.header[k];
      }
      // Without early stop every sample runs its whole duration, as before.
      EXPECT_EQ(f[steps], std::to_string(all_steps)) << "row " << i;
      const long s = std::stol(e[steps]);
      EXPECT_LE(s, all_steps) << "row " << i;
      stopped += s < all_steps;
      ++compared;
    }
    // The feature cannot be off unnoticed: a good share of each scenario's
    // samples stop early (a quarter or more of each, here).
    EXPECT_GE(stopped, std::max<long>(1, static_cast<long>(full.rows.size()) / 8)) << stopped << " stopped early";
    stopped_in_all += stopped;
  }
  EXPECT_EQ(compared, testing::under_sanitizer() ? 40 : 200);
  EXPECT_GT(stopped_in_all, 0);
}

// A moving reference never settles: on a circle that never ends, the EE
// follows it for the whole run.
TEST(SettleDetector, AMovingReferenceNeverSettles) {
  mm::Run run(load_scenario_arg("path_circle", {{"sim.duration", "5"}}));
  SettleDetector settle(run);
  bool settled = false;
  for (long k = 0; k < 5000; ++k) {
    run.step();
    settled = settled || settle.observe(run);
  }
  EXPECT_FALSE(settled);
  EXPECT_EQ(settle.unchanged_steps(), 0);
}

}  // namespace
}  // namespace mm::study

// The sweep's parts in process: the rows do not depend on the thread count,
// shards partition the indices, drawn values that break a rule give a
// rejected row with the rule, and the summary's counts and percentiles.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "core/util/input_error.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_runner.hpp"
#include "core/study/sweep_summary.hpp"

namespace mm::study {
namespace {

std::vector<std::string> vary_keys(const SweepSpec& spec) {
  std::vector<std::string> keys;
  for (const VaryRange& v : spec.varies) keys.push_back(v.key);
  return keys;
}

// Every row of the spec, wall time blanked, by index.
std::map<long, std::string> rows_of(const SweepSpec& spec, int threads) {
  const RunSpec base = load_sweep_base(spec);
  const CsvLayout layout = csv_layout(vary_keys(spec), base);
  std::map<long, std::string> rows;
  long last = -1;
  RunnerHooks hooks;
  hooks.on_result = [&](const SampleResult& r) {
    EXPECT_EQ(r.index, last + 1) << "results must arrive in index order";
    last = r.index;
    SampleResult copy = r;
    copy.summary.wall_s = 0;
    rows[r.index] = csv_row(copy, layout);
  };
  run_range(spec, base, {0, spec.samples}, threads, hooks);
  return rows;
}

SweepSpec short_spec() {
  SweepSpec spec;
  spec.samples = 10;
  spec.seed = 11;
  spec.duration = 4.0;
  spec.varies = {parse_vary("controller.k_e=0.5:2")};
  return spec;
}

TEST(Sweep, RowsDoNotDependOnTheThreadCount) {
  const SweepSpec spec = short_spec();
  const auto one = rows_of(spec, 1);
  EXPECT_EQ(one.size(), 10u);
  EXPECT_EQ(rows_of(spec, 3), one);
  EXPECT_EQ(rows_of(spec, 16), one);  // more threads than samples
}

TEST(Sweep, BrokenDrawsAreRejectedRowsNamingTheRule) {
  SweepSpec spec = short_spec();
  spec.samples = 40;
  spec.duration = 0.5;
  // rho' must stay below rho = 5: the top fifth of the range breaks it.
  spec.varies = {parse_vary("controller.rho_switch=3:6")};
  const RunSpec base = load_sweep_base(spec);
  int rejected = 0;
  for (long i = 0; i < spec.samples; ++i) {
    const SampleSetup s = build_sample(spec, base, i);
    ASSERT_EQ(s.vary_values.size(), 1u);
    const double rho_switch = s.vary_values[0];
    if (rho_switch >= 5.0) {
      ++rejected;
      EXPECT_FALSE(s.run) << rho_switch;
      EXPECT_NE(s.reason.find("--vary controller.rho_switch="), std::string::npos) << s.reason;
      EXPECT_NE(s.reason.find("rho' < rho"), std::string::npos) << s.reason;
      const SampleResult r = run_sample(s, spec.duration);
      const CsvLayout layout = csv_layout({"controller.rho_switch"}, base);
      const RowDigest d = digest_row(split_csv(csv_header(layout)), split_csv(csv_row(r, layout)));
      EXPECT_EQ(d.status, "rejected");
      EXPECT_EQ(d.reason, s.reason);
    } else if (rho_switch < 3.9) {  // well inside the other rules
      ASSERT_TRUE(s.run) << s.reason;
      EXPECT_EQ(s.run->robots.front().controller.rho_switch, rho_switch);
    }
  }
  EXPECT_GT(rejected, 2);
  EXPECT_LT(rejected, 20);
}

TEST(Sweep, RefusesKeysItDrawsAndBadMidpoints) {
  SweepSpec spec = short_spec();
  spec.sets = {{"target.x", "1.0"}};
  EXPECT_THROW(load_sweep_base(spec), InputError);
  spec.sets.clear();
  spec.varies = {parse_vary("controller.rho_swich=3:4")};  // misspelt
  try {
    load_sweep_base(spec);
    ADD_FAILURE() << "a misspelt --vary key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rho_swich"), std::string::npos) << e.what();
  }
  spec.varies.clear();
  spec.draw.margin = 2.1;  // joints 2 and 3 span 4.19 rad
  EXPECT_THROW(load_sweep_base(spec), InputError);
}

TEST(Sweep, ShardsPartitionTheIndices) {
  for (const long n : {1L, 7L, 10L, 1000L}) {
    for (const long m : {1L, 2L, 3L, 7L, 11L}) {
      long expect = 0;
      for (long k = 0; k < m; ++k) {
        const IndexRange r = shard_range(n, k, m);
        EXPECT_EQ(r.first, expect) << n << " " << k << "/" << m;
        EXPECT_GE(r.last, r.first);
        EXPECT_LE(r.last - r.first, n / m + 1);
        expect = r.last;
      }
      EXPECT_EQ(expect, n);
    }
  }
}

TEST(Sweep, IdentityNamesWhatMakesTheSamples) {
  const SweepSpec spec = short_spec();
  const RunSpec base = load_sweep_base(spec);
  const std::string id = sweep_identity(spec, base);
  EXPECT_EQ(id.rfind("# mmsim-headless sweep: ", 0), 0u);
  for (const char* part : {"samples=10", "seed=11", "duration=4.0", "--vary controller.k_e=0.5:2"}) {
    EXPECT_NE(id.find(part), std::string::npos) << part << " in " << id;
  }
  SweepSpec other = spec;
  other.seed = 12;
  EXPECT_NE(sweep_identity(other, base), id);
  other = spec;
  other.sets = {{"controller.k_m", "2.0"}};
  const RunSpec changed = load_sweep_base(other);
  SweepSpec same_args = spec;  // the content changed: the hash differs
  EXPECT_NE(sweep_identity(same_args, changed), id);
}

TEST(SweepCsv, SplitsQuotedFields) {
  EXPECT_EQ(split_csv("1,ok,,\"a, \"\"b\"\"\""), (std::vector<std::string>{"1", "ok", "", "a, \"b\""}));
  SampleResult r;
  r.index = 4;
  r.rejected = true;
  r.reason = "key 'x': a, \"b\"\nc";
  r.vary_values = {2.5};
  const CsvLayout layout{{"controller.k_e"}, {3}, false};
  const std::vector<std::string> header = split_csv(csv_header(layout));
  const std::vector<std::string> fields = split_csv(csv_row(r, layout));
  ASSERT_EQ(fields.size(), header.size());
  EXPECT_EQ(fields[2], "2.5");
  EXPECT_EQ(fields.back(), "key 'x': a, \"b\" c");
  EXPECT_THROW(digest_row(header, {"1", "ok"}), std::invalid_argument);
}

TEST(SweepSummary, PercentilesByNearestRank) {
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_EQ(percentile(v, 50), 5);
  EXPECT_EQ(percentile(v, 90), 9);
  EXPECT_EQ(percentile(v, 99), 10);
  EXPECT_EQ(percentile(v, 100), 10);
  EXPECT_EQ(percentile({3.0}, 50), 3.0);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(SweepSummary, CountsAndNamesTheWorst) {
  std::vector<RowDigest> rows;
  const auto row = [&](long i, const char* status, bool conv, double t, double err) {
    RowDigest d;
    d.index = i;
    d.status = status;
    d.converged = conv;
    d.t_converged = t;
    d.final_error = err;
    rows.push_back(d);
    return &rows.back();
  };
  row(3, "ok", true, 12.0, 1e-4);
  row(1, "ok", true, 30.0, 1e-4);
  row(0, "ok", false, 0, 0.5)->broke[static_cast<int>(Guarantee::Rho)] = true;
  row(2, "ok", false, 0, 2.0);
  row(4, "rejected", false, 0, 0)->reason = "key 'controller.rho_switch': rho' < rho";
  const std::string text = sweep_summary_text(rows);
  for (const char* part : {"5 samples, 4 run, 1 rejected", "converged        2 of 4 (50%)", "p50 12 s", "max 30 s",
                           "(10) ||J^+|| > rho: 1", "not converged    2 (error 2 m), 0 (error 0.5 m)",
                           "slowest          1 (30 s), 3 (12 s)", "violating        0 ((10))",
                           "rejected         4 (key 'controller.rho_switch'"}) {
    EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in:\n" << text;
  }
}

}  // namespace
}  // namespace mm::study

// Two sides' rows paired by sample (src/core/study/paired_compare.hpp),
// against values worked out by hand: who won each pair, the median of the
// paired differences, the interval's width and its repeatability, rejected
// and unpaired rows, and each side's violations.
#include "core/study/paired_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace mm::study {
namespace {

RowDigest row(long sample, bool converged, double t, const std::string& status = "ok") {
  RowDigest d;
  d.index = d.sample = sample;
  d.status = status;
  d.converged = converged;
  d.t_converged = converged ? t : NAN;
  return d;
}

TEST(PairedCompare, PairsBySampleAndCountsTheWinners) {
  // Samples 0..5 on both sides; 6 only on A; 7 rejected on B.
  const std::vector<RowDigest> a = {row(0, true, 10), row(1, true, 5), row(2, false, 0), row(3, true, 8),
                                    row(4, false, 0), row(5, true, 3), row(6, true, 1),  row(7, true, 2)};
  std::vector<RowDigest> b = {row(5, true, 3),
                              row(0, true, 9),
                              row(1, true, 7),
                              row(2, true, 4),
                              row(3, false, 0),
                              row(4, false, 0),
                              row(7, false, 0, "rejected")};
  b[1].broke[static_cast<int>(Guarantee::Rho)] = true;
  const PairedComparison c = compare_paired(a, b);
  EXPECT_EQ(c.pairs, 6);  // 0..5: 6 has no B row, 7 is rejected on B
  EXPECT_EQ(c.a.rows, 8);
  EXPECT_EQ(c.b.rows, 7);
  EXPECT_EQ(c.b.rejected, 1);
  EXPECT_EQ(c.a.converged, 4);  // 0, 1, 3, 5
  EXPECT_EQ(c.b.converged, 4);  // 0, 1, 2, 5
  // A wins 1 (5 < 7) and 3 (B did not converge); B wins 0 (9 < 10) and 2;
  // 4 (neither converged) and 5 (3 = 3) are nobody's.
  EXPECT_EQ(c.a.faster, 2);
  EXPECT_EQ(c.b.faster, 2);
  EXPECT_EQ(c.ties, 2);
  // Both converged at 0, 1 and 5: B - A = -1, +2, 0, by sample.
  ASSERT_EQ(c.both_converged, 3);
  EXPECT_EQ(c.differences, (std::vector<double>{-1.0, 2.0, 0.0}));
  EXPECT_DOUBLE_EQ(c.median, 0.0);
  EXPECT_LE(c.low, c.median);
  EXPECT_GE(c.high, c.median);
  EXPECT_GE(c.low, -1.0);  // a median of draws from {-1, 0, 2} lies in [-1, 2]
  EXPECT_LE(c.high, 2.0);
  EXPECT_EQ(c.b.broke[static_cast<int>(Guarantee::Rho)], 1);
  EXPECT_EQ(c.a.broke[static_cast<int>(Guarantee::Rho)], 0);
}

TEST(PairedCompare, TheIntervalIsRepeatableAndNarrowsWithMoreSamples) {
  std::vector<RowDigest> a, b, a4, b4;
  // Differences 0.1 * (k % 10) - 0.45: median 0, spread +-0.45.
  for (long k = 0; k < 40; ++k) {
    a.push_back(row(k, true, 10));
    b.push_back(row(k, true, 10 + 0.1 * static_cast<double>(k % 10) - 0.45));
  }
  for (long k = 0; k < 400; ++k) {
    a4.push_back(row(k, true, 10));
    b4.push_back(row(k, true, 10 + 0.1 * static_cast<double>(k % 10) - 0.45));
  }
  const PairedComparison c = compare_paired(a, b), again = compare_paired(a, b);
  EXPECT_NEAR(c.median, 0.0, 1e-12);
  EXPECT_EQ(c.low, again.low);
  EXPECT_EQ(c.high, again.high);
  EXPECT_EQ(c.resamples, 2000);
  const PairedComparison many = compare_paired(a4, b4);
  EXPECT_GT(c.high - c.low, 0.0);
  EXPECT_LT(many.high - many.low, c.high - c.low);
  // Every difference the same: the interval is that one value.
  std::vector<RowDigest> same;
  for (long k = 0; k < 20; ++k) same.push_back(row(k, true, 10.5));
  const PairedComparison flat = compare_paired(a, same);
  EXPECT_DOUBLE_EQ(flat.low, 0.5);
  EXPECT_DOUBLE_EQ(flat.high, 0.5);
}

TEST(PairedCompare, TheTextSaysEachNumber) {
  const std::vector<RowDigest> a = {row(0, true, 4), row(1, true, 6)}, b = {row(0, true, 3), row(1, false, 0)};
  PairedComparison c = compare_paired(a, b);
  c.a.label = "rho' = 3.5";
  c.b.label = "rho' = 4.5";
  const std::string t = paired_text(c);
  EXPECT_NE(t.find("A: rho' = 3.5"), std::string::npos) << t;
  EXPECT_NE(t.find("paired           2 samples"), std::string::npos) << t;
  EXPECT_NE(t.find("converged        A 2 (100%), B 1 (50%)"), std::string::npos) << t;
  EXPECT_NE(t.find("faster           A 1 (50%), B 1 (50%), neither 0"), std::string::npos) << t;
  EXPECT_NE(t.find("median -1 s, 95% interval [-1, -1] s"), std::string::npos) << t;
}

}  // namespace
}  // namespace mm::study

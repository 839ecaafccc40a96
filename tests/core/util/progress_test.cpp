// The progress display: the text (count, percentage, rate, ETA, bar), the
// in-place redraw on a terminal, and the sparse plain lines elsewhere.
#include "core/util/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace mm {
namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Progress, TextHasCountRateAndEta) {
  // 250 of 1000 in 10 s: 25 per second, 750 left take 30 s.
  EXPECT_EQ(progress_text("sweep", 250, 1000, 10.0, 8), "sweep [##......]  250/1000   25%  25.0/s  ETA 0:30");
  EXPECT_EQ(progress_text("render", 0, 10, 0.0, 0), "render  0/10    0%  0.0/s  ETA ?");
  EXPECT_EQ(clock_text(3725), "1:02:05");
  EXPECT_EQ(clock_text(59.6), "1:00");
}

TEST(Progress, TerminalRedrawsInPlaceAtMostTenTimesASecond) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p("sweep", 100, f, true);
  for (int k = 1; k <= 100; ++k) p.update(k, 0.01 * k);  // 1 s in steps of 10 ms
  p.finish(100, 1.0);
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_GE(count(out, "\r"), 9u);
  EXPECT_LE(count(out, "\r"), 12u);
  EXPECT_EQ(count(out, "\n"), 1u);  // only after the last bar
  EXPECT_NE(out.find("100/100  100%"), std::string::npos) << out;
}

TEST(Progress, PlainLinesOnlyEveryPeriodAndNoneForShortJobs) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress quick("sweep", 10, f, false, 10.0);
    for (int k = 1; k <= 10; ++k) quick.update(k, 0.5 * k);  // 5 s in all
    quick.finish(10, 5.0);
  }
  EXPECT_EQ(read_all(f), "");
  Progress slow("sweep", 100, f, false, 10.0);
  for (int k = 1; k <= 100; ++k) slow.update(k, 0.35 * k);  // 35 s: lines at 10, 20, 30 s
  slow.finish(100, 35.0);
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_EQ(count(out, "\n"), 4u) << out;
  EXPECT_EQ(count(out, "\r"), 0u);
  EXPECT_EQ(count(out, "["), 0u) << "no bar in a log";
  EXPECT_NE(out.find("sweep  100/100  100%"), std::string::npos) << out;
}

}  // namespace
}  // namespace mm

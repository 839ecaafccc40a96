// The panel plots' samples (src/ui/plot_buffer.hpp): the sample nearest to
// the pointer's time, and its read-out.
#include "ui/plot_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mm::ui {
namespace {

PlotBuffer with_times(std::initializer_list<double> times, int capacity = 8) {
  PlotBuffer b(capacity);
  float v = 1.0f;
  for (double t : times) {
    b.push(t, {2.0f, v, NAN, 0, 0, 0, 0});
    v += 1.0f;
  }
  return b;
}

TEST(PlotBuffer, NearestSampleInTime) {
  const PlotBuffer b = with_times({0.0, 0.1, 0.2, 0.4});
  EXPECT_EQ(b.nearest(-5.0), 0);
  EXPECT_EQ(b.nearest(0.04), 0);
  EXPECT_EQ(b.nearest(0.06), 1);
  EXPECT_EQ(b.nearest(0.2), 2);
  EXPECT_EQ(b.nearest(0.29), 2);
  EXPECT_EQ(b.nearest(0.31), 3);
  EXPECT_EQ(b.nearest(9.0), 3);
  EXPECT_EQ(PlotBuffer(4).nearest(1.0), -1);
}

TEST(PlotBuffer, NearestAfterTheRingWrapped) {
  // Capacity 3: 0.0 and 0.1 were dropped; i = 0 is t = 0.2.
  const PlotBuffer b = with_times({0.0, 0.1, 0.2, 0.3, 0.4}, 3);
  ASSERT_EQ(b.size(), 3);
  EXPECT_EQ(b.nearest(0.0), 0);
  EXPECT_DOUBLE_EQ(b.time(b.nearest(0.33)), 0.3);
  EXPECT_DOUBLE_EQ(b.time(b.nearest(0.5)), 0.4);
}

TEST(PlotBuffer, ReadoutNamesTheTimeAndTheValue) {
  const PlotBuffer b = with_times({0.0, 1.25});
  EXPECT_EQ(readout_text(b, 1, kJpinv, "‖J⁺‖"), "t = 1.250 s\n‖J⁺‖ = 2");
  EXPECT_EQ(readout_text(b, 0, kMode, "mode"), "t = 0.000 s\nmode p");
  EXPECT_EQ(readout_text(b, 0, kDFeas, "d"), "t = 0.000 s\nd = inf");
}

TEST(PlotBuffer, MaxAbsOverTheWindowSkipsOlderAndNonFinite) {
  PlotBuffer b(8);
  b.push(0.0, {0, 9.0f, NAN, -7.0f, 0, 0, 0});
  b.push(1.0, {0, 2.0f, INFINITY, -3.0f, 0, 0, 0});
  b.push(2.0, {0, -2.5f, 0.5f, 1.0f, 0, 0, 0});
  EXPECT_FLOAT_EQ(b.max_abs(kJpinv, 0.0), 9.0f);
  EXPECT_FLOAT_EQ(b.max_abs(kJpinv, 0.5), 2.5f);  // t = 0 is before the window
  EXPECT_FLOAT_EQ(b.max_abs(kAlign, 1.0), 3.0f);
  EXPECT_FLOAT_EQ(b.max_abs(kDFeas, 0.0), 0.5f);  // NaN and inf are left out
  EXPECT_FLOAT_EQ(b.max_abs(kAlign, 5.0), 0.0f);
  EXPECT_FLOAT_EQ(PlotBuffer(4).max_abs(kAlign, 0.0), 0.0f);
}

}  // namespace
}  // namespace mm::ui

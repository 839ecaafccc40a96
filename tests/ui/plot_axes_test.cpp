// The plots' time ticks and threshold lines (ui/plot_axes.hpp).
#include "ui/plot_axes.hpp"

#include <gtest/gtest.h>

namespace mm::ui {
namespace {

TEST(TimeTicks, OneTwoFiveStepsAtLeastTheirGapApart) {
  // A 10 s window 300 px wide: 50 px is 1.67 s, so ticks every 2 s.
  EXPECT_DOUBLE_EQ(time_tick_step(10.0, 300.0f), 2.0);
  EXPECT_DOUBLE_EQ(time_tick_step(60.0, 300.0f), 10.0);
  EXPECT_DOUBLE_EQ(time_tick_step(2.0, 300.0f), 0.5);
  for (double span : {2.0, 7.0, 10.0, 33.0, 60.0}) {
    for (float w : {120.0f, 300.0f, 800.0f}) {
      const double step = time_tick_step(span, w);
      EXPECT_GE(step * w / span, 50.0 - 1e-9) << span << " s in " << w << " px";
      EXPECT_LT(step * w / span, 5.0 * 50.0) << span << " s in " << w << " px";
    }
  }
}

TEST(SpreadLines, KeepsLinesApartThatWouldBlur) {
  // |align| on [0, 2] in 70 px: eps_m = 0.05, eps_m' = 0.15 and delta_p =
  // 0.4 land 3.2 px apart, then 8 px: the first two are spread to 4 px.
  const std::vector<float> ys = {68.3f, 65.1f, 57.0f};
  const std::vector<float> out = spread_lines(ys, 4.0f);
  EXPECT_FLOAT_EQ(out[0], 68.3f);
  EXPECT_FLOAT_EQ(out[1], 64.3f);
  EXPECT_FLOAT_EQ(out[2], 57.0f);
  // Lines already apart stay where they are, in any order given.
  EXPECT_EQ(spread_lines({10.0f, 50.0f, 30.0f}, 4.0f), (std::vector<float>{10.0f, 50.0f, 30.0f}));
  // Equal values are one line.
  EXPECT_EQ(spread_lines({20.0f, 20.0f}, 4.0f), (std::vector<float>{20.0f, 20.0f}));
  // Three within a pixel: each neighbour pair ends up min_gap apart.
  const std::vector<float> packed = spread_lines({40.0f, 40.5f, 40.8f}, 4.0f);
  EXPECT_FLOAT_EQ(packed[2], 40.8f);
  EXPECT_FLOAT_EQ(packed[1], 36.8f);
  EXPECT_FLOAT_EQ(packed[0], 32.8f);
}

}  // namespace
}  // namespace mm::ui

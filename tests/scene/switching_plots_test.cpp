// The switching plots' one table (src/scene/switching_plots.hpp), which
// the window's Plots section and render --plot both draw: its lines are
// the thresholds in force, and each range holds them and the samples in
// 1-2-5 steps, ||J^+|| at most 2 rho.
#include "scene/switching_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mm::scene {
namespace {

TEST(SwitchingPlots, NiceCeilIsTheNextOneTwoOrFive) {
  EXPECT_DOUBLE_EQ(nice_ceil(0.48), 0.5);
  EXPECT_DOUBLE_EQ(nice_ceil(0.5), 0.5);
  EXPECT_DOUBLE_EQ(nice_ceil(0.51), 1.0);
  EXPECT_DOUBLE_EQ(nice_ceil(1.07), 2.0);
  EXPECT_DOUBLE_EQ(nice_ceil(2.0), 2.0);
  EXPECT_DOUBLE_EQ(nice_ceil(6.0), 10.0);
  EXPECT_NEAR(nice_ceil(0.012), 0.02, 1e-15);
  EXPECT_NEAR(nice_ceil(3.0 * 0.1), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(nice_ceil(0.0), 0.0);
  EXPECT_DOUBLE_EQ(nice_ceil(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(nice_ceil(NAN), 0.0);
}

TEST(SwitchingPlots, TheLinesAreTheThresholdsInForce) {
  ControllerParams p;
  p.rho = 6.0;
  p.rho_switch = 4.5;
  p.eps_e = 0.04;
  p.eps_e_switch = 0.2;
  p.eps_m = 0.03;
  p.eps_m_switch = 0.1;
  p.delta_p = 0.5;
  const std::vector<SwitchingPlot> plots = switching_plots(p);
  ASSERT_EQ(plots.size(), 3u);
  EXPECT_EQ(plots[0].quantity, PlotQuantity::Jpinv);
  ASSERT_EQ(plots[0].lines.size(), 2u);
  EXPECT_EQ(plots[0].lines[0].value, 6.0);
  EXPECT_FALSE(plots[0].lines[0].dashed);  // the bound (10)
  EXPECT_EQ(plots[0].lines[1].value, 4.5);
  EXPECT_TRUE(plots[0].lines[1].dashed);  // the switch (12)
  EXPECT_EQ(plots[1].lines[1].value, 0.2);
  EXPECT_EQ(plots[2].quantity, PlotQuantity::AbsAlign);
  ASSERT_EQ(plots[2].lines.size(), 3u);
  EXPECT_EQ(plots[2].lines[2].value, 0.5);
  EXPECT_TRUE(plots[2].lines[2].reference);
  for (const SwitchingPlot& sp : plots) {
    for (const PlotLine& l : sp.lines) {
      EXPECT_GT(sp.top(0.0), l.value) << sp.title << ": " << l.label << " out of the empty plot's range";
      EXPECT_NE(l.label.find(" = "), std::string::npos) << l.label;
    }
  }
}

TEST(SwitchingPlots, TheRangeGrowsInStepsAndJpinvStopsAtTwoRho) {
  ControllerParams p;  // rho = 5, eps^e' = 0.15
  const std::vector<SwitchingPlot> plots = switching_plots(p);
  const SwitchingPlot& jp = plots[0];
  EXPECT_DOUBLE_EQ(jp.top(0.0), 10.0);  // nice_ceil(1.2 rho = 6)
  EXPECT_DOUBLE_EQ(jp.top(9.0), 10.0);
  EXPECT_DOUBLE_EQ(jp.top(1e6), 10.0);  // capped at 2 rho
  const SwitchingPlot& d = plots[1];
  EXPECT_DOUBLE_EQ(d.top(0.0), 0.5);  // nice_ceil(2 eps^e' = 0.3)
  EXPECT_DOUBLE_EQ(d.top(0.7), 1.0);
  EXPECT_DOUBLE_EQ(d.top(3.0), 5.0);  // no cap
}

}  // namespace
}  // namespace mm::scene

// The sweep's distribution: q uniform in F with the margin (A q <= b
// included), heading uniform, target uniform in the disc; sample i a
// function of (seed, i) alone; --vary values in their ranges, from their own
// stream.
#include "core/study/sample_draw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/util/input_error.hpp"
#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/io/scenario_writer.hpp"
#include "core/model/kinematics.hpp"
#include "core/study/vary.hpp"

namespace mm::study {
namespace {

Scenario drawn(const Scenario& base, std::uint64_t seed, std::uint64_t index) {
  Scenario s = base;
  EXPECT_TRUE(draw_initial(s, s.path, seed, index));
  return s;
}

TEST(SampleDraw, SampleDependsOnlyOnSeedAndIndex) {
  const Scenario base = load_scenario_arg("paper_3r");
  // Drawn out of order and again: the same values, bit for bit.
  const Scenario a = drawn(base, 7, 42);
  drawn(base, 7, 3);
  const Scenario b = drawn(base, 7, 42);
  EXPECT_EQ(a.initial.q, b.initial.q);
  EXPECT_EQ(a.initial.theta, b.initial.theta);
  EXPECT_EQ(a.path.target, b.path.target);
  EXPECT_NE(drawn(base, 7, 43).initial.q, a.initial.q);
  EXPECT_NE(drawn(base, 8, 42).initial.q, a.initial.q);
}

// A transport's sample: each robot's q inside F with the margin, and its
// platform where the EE sits on the grasp point. The loader's own start rule
// (core/io/coop_loader.cpp, check_start) then accepts the drawn run as a
// file, and reads back the same start.
TEST(SampleDraw, ATransportSampleStartsEveryEEOnItsGraspPoint) {
  const RunSpec base = load_run_arg("coop_triangle", {});
  ASSERT_TRUE(base.cooperative());
  const SampleSpec spec;
  for (std::uint64_t i = 0; i < 50; ++i) {
    RunSpec run = base;
    ASSERT_TRUE(draw_grasping_starts(run, 3, i, spec));
    const Pose2& start = run.transport->object_path.poses.front();
    for (std::size_t r = 0; r < run.robots.size(); ++r) {
      const RobotSpec& s = run.robots[r];
      EXPECT_GE(feasible_distance(s.robot, s.initial.q), spec.margin - 1e-12);
      EXPECT_LT(std::abs(s.initial.theta), std::numbers::pi + 1e-15);
      Kinematics k;
      compute_kinematics(s.robot, s.initial, k);
      EXPECT_LT((k.p_e - object_point(start, run.transport->grasps[r])).norm(), 1e-12) << i << " robot " << r;
      if (i == 0) {
        EXPECT_NE(s.initial.q, base.robots[r].initial.q);
      }
    }
    const RunSpec again = load_run_text(run_to_toml(run), "drawn", {});
    for (std::size_t r = 0; r < run.robots.size(); ++r) {
      EXPECT_NEAR(again.robots[r].initial.x, run.robots[r].initial.x, 1e-9);
      EXPECT_NEAR(again.robots[r].initial.q[0], run.robots[r].initial.q[0], 1e-12);
    }
  }
  // Robots are drawn from one stream in order: robot 1 differs from robot 0.
  RunSpec run = base;
  draw_grasping_starts(run, 3, 0, spec);
  EXPECT_NE(run.robots[0].initial.q.head(3), run.robots[1].initial.q.head(3));
}

TEST(SampleDraw, ATransportsDrawnKeysAreRefused) {
  EXPECT_TRUE(is_drawn_key("robots.0.platform.x"));
  EXPECT_TRUE(is_drawn_key("robots.12.platform.theta"));
  EXPECT_TRUE(is_drawn_key("robots.1.joints.3.q0"));
  EXPECT_FALSE(is_drawn_key("robots.1.joints.3.min"));
  EXPECT_FALSE(is_drawn_key("robots.1.controller.rho_switch"));
  EXPECT_FALSE(is_drawn_key("robots.1.grasp"));
  EXPECT_FALSE(is_drawn_key("robots.0.platform.joint_offset"));  // the body, not the start
  EXPECT_FALSE(is_drawn_key("object_path.speed"));
}

TEST(SampleDraw, StaysInsideTheDocumentedRanges) {
  Scenario base = load_scenario_arg("paper_3r");
  base.initial.x = 1.5;  // the disc is centred on the platform position
  base.initial.y = -0.5;
  const SampleSpec spec;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const Scenario s = drawn(base, 1, i);
    for (int j = 0; j < s.robot.n; ++j) {
      const Joint& joint = s.robot.joints[j];
      if (joint.has_min()) {
        EXPECT_GE(s.initial.q[j], joint.min + spec.margin);
      }
      if (joint.has_max()) {
        EXPECT_LE(s.initial.q[j], joint.max - spec.margin);
      }
      if (!joint.has_min() && !joint.has_max()) {
        EXPECT_LT(std::abs(s.initial.q[j]), std::numbers::pi + 1e-15);
      }
    }
    EXPECT_LT(std::abs(s.initial.theta), std::numbers::pi + 1e-15);
    EXPECT_LE((s.path.target - Vec2(1.5, -0.5)).norm(), spec.target_radius);
    EXPECT_EQ(s.path.kind, PathKind::SetPoint);
  }
}

// Uniform, not just bounded: the means and the share of targets in the
// inner half-radius disc (a quarter of the area) match within 5 sigma.
// A revolute joint with one limit: one turn of angles beyond it, shrunk by
// the margin at the limit's side; never an infinite bound.
TEST(SampleDraw, OneSidedRevoluteLimitDrawsOneTurnBeyondIt) {
  Scenario base = load_scenario_arg("paper_3r");
  base.robot.joints[2].max = INFINITY;  // as a file that gives only min
  base.robot.joints[1].min = -INFINITY;
  ASSERT_FALSE(base.robot.joints[2].has_max());
  ASSERT_FALSE(base.robot.joints[1].has_min());
  const SampleSpec spec;
  double lo2 = INFINITY, hi2 = -INFINITY;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const Scenario s = drawn(base, 3, i);
    const double q2 = s.initial.q[2], q1 = s.initial.q[1];
    ASSERT_TRUE(std::isfinite(q2) && std::isfinite(q1)) << i;
    EXPECT_GE(q2, base.robot.joints[2].min + spec.margin);
    EXPECT_LE(q2, base.robot.joints[2].min + spec.margin + 2 * std::numbers::pi);
    EXPECT_LE(q1, base.robot.joints[1].max - spec.margin);
    EXPECT_GE(q1, base.robot.joints[1].max - spec.margin - 2 * std::numbers::pi);
    lo2 = std::min(lo2, q2);
    hi2 = std::max(hi2, q2);
  }
  // It spreads over the whole turn, not a sliver of it.
  EXPECT_GT(hi2 - lo2, 0.95 * 2 * std::numbers::pi);
}

TEST(SampleDraw, IsUniform) {
  const Scenario base = load_scenario_arg("paper_3r");
  const int n = 4000;
  double mean_q2 = 0, mean_theta = 0;
  int inner = 0;
  for (int i = 0; i < n; ++i) {
    const Scenario s = drawn(base, 5, static_cast<std::uint64_t>(i));
    mean_q2 += s.initial.q[1] / n;
    mean_theta += s.initial.theta / n;
    inner += (s.path.target - Vec2(s.initial.x, s.initial.y)).norm() < 2.0;
  }
  const Joint& j = base.robot.joints[1];
  const double width = j.max - j.min - 0.4;
  EXPECT_NEAR(mean_q2, 0.5 * (j.min + j.max), 5 * width / std::sqrt(12.0 * n));
  EXPECT_NEAR(mean_theta, 0.0, 5 * 2 * std::numbers::pi / std::sqrt(12.0 * n));
  EXPECT_NEAR(inner / double(n), 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
}

TEST(SampleDraw, LinearConstraintsHoldWithTheMargin) {
  // q2 + q3 <= 0.5 cuts off a large part of the box.
  const Scenario base = load_scenario_arg("paper_3r", {{"constraints.A", "[[0.0, 1.0, 1.0]]"},
                                                       {"constraints.b", "[0.5]"},
                                                       {"joints.2.q0", "0.0"},
                                                       {"joints.3.q0", "0.0"},
                                                       {"joints.2.q_star", "0.8"},
                                                       {"joints.3.q_star", "-1.0"}});
  int box_draws_outside = 0;
  for (std::uint64_t i = 0; i < 500; ++i) {
    const Scenario s = drawn(base, 3, i);
    EXPECT_LE(s.initial.q[1] + s.initial.q[2], 0.5 - 0.2 / std::sqrt(2.0) + 1e-12);
    EXPECT_GE(feasible_distance(s.robot, s.initial.q), 0.2 - 1e-12);
    // Without the rows of A, the first draw of this sample:
    Scenario box = base;
    box.robot.A.resize(0, box.robot.n);
    box.robot.b.resize(0);
    draw_initial(box, box.path, 3, i);
    box_draws_outside += box.initial.q[1] + box.initial.q[2] > 0.5;
  }
  EXPECT_GT(box_draws_outside, 50) << "the constraint cuts off too little to test the redraw";
}

TEST(SampleDraw, ReportsAMarginThatLeavesNoRoom) {
  Scenario s = load_scenario_arg("paper_3r");
  SampleSpec spec;
  spec.margin = 10.0;
  EXPECT_FALSE(draw_initial(s, s.path, 1, 0, spec));
}

TEST(Vary, ParsesAndRefuses) {
  const VaryRange r = parse_vary("controller.rho_switch=3:4.5");
  EXPECT_EQ(r.key, "controller.rho_switch");
  EXPECT_EQ(r.lo, 3.0);
  EXPECT_EQ(r.hi, 4.5);
  for (const char* bad : {"controller.rho_switch", "controller.rho_switch=3", "=1:2", "controller.rho_switch=a:2",
                          "controller.rho_switch=4:3", "controller.rho_switch=1:inf", "joints.2.q0=0:1",
                          "platform.theta=0:1", "target.x=0:1"}) {
    EXPECT_THROW(parse_vary(bad), InputError) << bad;
  }
  try {
    parse_vary("controller.rho_switch=4:3");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("LO must be <= HI"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--vary controller.rho_switch=4:3"), std::string::npos);
  }
}

TEST(Vary, DrawsInRangeFromItsOwnStream) {
  const std::vector<VaryRange> ranges = {parse_vary("controller.k_e=0.5:2"), parse_vary("controller.rho=6:6")};
  double lo = 1e9, hi = -1e9;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::vector<double> v = draw_vary(ranges, 9, i);
    ASSERT_EQ(v.size(), 2u);
    lo = std::min(lo, v[0]);
    hi = std::max(hi, v[0]);
    EXPECT_EQ(v[1], 6.0);
    EXPECT_EQ(v, draw_vary(ranges, 9, i));
  }
  EXPECT_GE(lo, 0.5);
  EXPECT_LT(hi, 2.0);
  EXPECT_LT(lo, 0.52);  // and it fills the range
  EXPECT_GT(hi, 1.98);
  // The vary stream is not the state stream: the first values differ.
  std::mt19937_64 state = sample_generator(9, 0, 0), vary = sample_generator(9, 0, 1);
  EXPECT_NE(state(), vary());
}

TEST(Vary, OverridesReadBackExactly) {
  for (const double v : {0.1, 1.0 / 3.0, 3.0, -2.5e-7, 123456789.123}) {
    const std::string text = exact_number(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_NE(text.find_first_of(".eE"), std::string::npos) << text << " would read as a TOML integer";
  }
  const Scenario s = load_scenario_arg("paper_3r", vary_overrides({parse_vary("controller.k_e=0:1")}, {1.0 / 3.0}));
  EXPECT_EQ(s.controller.k_e, 1.0 / 3.0);
}

}  // namespace
}  // namespace mm::study

// The object's pose path and the grasp reference: derivatives against
// central differences, rest at every vertex, lengths by hand.
#include "core/path/pose_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/transport.hpp"

namespace mm {
namespace {

PosePath make_path() {
  PosePath p;
  p.poses = {{Vec2(0.0, 0.0), 0.0}, {Vec2(3.0, 4.0), 0.0}, {Vec2(3.0, 4.0), 0.5}, {Vec2(1.0, 5.0), -0.2}};
  p.heading_scale = 2.0;
  p.speed = 0.1;
  p.prepare();
  return p;
}

TEST(PosePath, SegmentLengthsCountTurnsThroughTheHeadingScale) {
  const PosePath p = make_path();
  ASSERT_EQ(p.cumulative.size(), 4u);
  EXPECT_DOUBLE_EQ(p.segment_length(0), 5.0);                          // 3-4-5, no turn
  EXPECT_DOUBLE_EQ(p.segment_length(1), 1.0);                          // a pure turn: 2 m x 0.5 rad
  EXPECT_DOUBLE_EQ(p.segment_length(2), std::sqrt(4.0 + 1.0 + 1.96));  // |(-2, 1)|^2 + (2 x 0.7)^2
}

TEST(PosePath, DerivativesMatchCentralDifferences) {
  const PosePath p = make_path();
  const double h = 1e-6;
  for (double s = 0.05; s < p.total_length(); s += 0.173) {
    const PoseSample a = sample_pose_path(p, s - h), b = sample_pose_path(p, s + h), m = sample_pose_path(p, s);
    if (std::abs(s - p.cumulative[1]) < 2 * h || std::abs(s - p.cumulative[2]) < 2 * h) continue;
    EXPECT_NEAR(m.dp_ds.x(), (b.pose.p.x() - a.pose.p.x()) / (2 * h), 1e-6) << "s = " << s;
    EXPECT_NEAR(m.dp_ds.y(), (b.pose.p.y() - a.pose.p.y()) / (2 * h), 1e-6) << "s = " << s;
    EXPECT_NEAR(m.dphi_ds, (b.pose.phi - a.pose.phi) / (2 * h), 1e-6) << "s = " << s;
    EXPECT_FALSE(m.finished);
  }
}

TEST(PosePath, RestsAtEveryVertexAndEndsFinishedOnTheLastPose) {
  const PosePath p = make_path();
  for (std::size_t k = 0; k + 1 < p.cumulative.size(); ++k) {
    const PoseSample at = sample_pose_path(p, p.cumulative[k]);
    EXPECT_NEAR((at.pose.p - p.poses[k].p).norm(), 0.0, 1e-12);
    EXPECT_NEAR(at.pose.phi, p.poses[k].phi, 1e-12);
    EXPECT_NEAR(at.dp_ds.norm() + std::abs(at.dphi_ds), 0.0, 1e-12) << "vertex " << k;
    const PoseSample before = sample_pose_path(p, p.cumulative[k + 1] - 1e-9);
    EXPECT_NEAR(before.dp_ds.norm() + std::abs(before.dphi_ds), 0.0, 1e-7) << "end of segment " << k;
  }
  const PoseSample end = sample_pose_path(p, p.total_length() + 1.0);
  EXPECT_TRUE(end.finished);
  EXPECT_EQ(end.pose.p, p.poses.back().p);
  EXPECT_EQ(end.dp_ds, Vec2::Zero());
}

TEST(GraspReference, PointAndTangentFollowTheObjectFrame) {
  const PosePath p = make_path();
  const Vec2 g(0.4, -0.3);
  const GraspReference ref(p, g);
  const double h = 1e-6;
  for (double s = 0.3; s < p.total_length(); s += 0.41) {
    const PoseSample ps = sample_pose_path(p, s);
    const RefSample r = ref.sample(s);
    const double c = std::cos(ps.pose.phi), sn = std::sin(ps.pose.phi);
    EXPECT_NEAR((r.p - (ps.pose.p + Vec2(c * 0.4 + sn * 0.3, sn * 0.4 - c * 0.3))).norm(), 0.0, 1e-12);
    const Vec2 fd = (ref.sample(s + h).p - ref.sample(s - h).p) / (2 * h);
    EXPECT_NEAR((r.tangent - fd).norm(), 0.0, 1e-6) << "s = " << s;
  }
}

}  // namespace
}  // namespace mm

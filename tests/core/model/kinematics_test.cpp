// Kinematics identities: the Jacobian against finite differences of FK,
// ||J^+|| against an SVD, d(q, F^c) on cases worked by hand, and (5).
#include "core/model/kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

namespace mm {
namespace {

Robot make_robot(const std::vector<JointType>& types, double offset) {
  Robot r;
  r.n = static_cast<int>(types.size());
  r.joint_offset = offset;
  for (int i = 0; i < r.n; ++i) {
    r.joints[i].type = types[i];
    r.joints[i].length = 0.3 + 0.1 * i;
    if (i > 0) {
      r.joints[i].min = types[i] == JointType::Prismatic ? 0.05 : -2.0;
      r.joints[i].max = types[i] == JointType::Prismatic ? 0.6 : 2.0;
    }
  }
  r.A.resize(0, r.n);
  r.b.resize(0);
  return r;
}

State random_state(const Robot& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.x = 2 * u(rng);
  s.y = 2 * u(rng);
  s.theta = 3 * u(rng);
  s.q.resize(r.n);
  for (int i = 0; i < r.n; ++i) {
    s.q[i] = r.joints[i].type == JointType::Prismatic ? 0.3 + 0.2 * u(rng) : 1.5 * u(rng);
  }
  return s;
}

Vec2 ee(const Robot& r, const State& s) {
  Kinematics k;
  compute_kinematics(r, s, k);
  return k.p_e;
}

class ChainTest : public ::testing::TestWithParam<std::vector<JointType>> {};

TEST_P(ChainTest, JacobianMatchesCentralDifferences) {
  const Robot robot = make_robot(GetParam(), -0.17);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(robot, rng);
    Kinematics k;
    compute_kinematics(robot, s, k);
    const double h = 1e-6;
    for (int i = 0; i < robot.n; ++i) {
      State sp = s, sm = s;
      sp.q[i] += h;
      sm.q[i] -= h;
      const Vec2 fd = (ee(robot, sp) - ee(robot, sm)) / (2 * h);
      EXPECT_NEAR(fd.x(), k.J(0, i), 1e-7) << "joint " << i;
      EXPECT_NEAR(fd.y(), k.J(1, i), 1e-7) << "joint " << i;
    }
  }
}

// (5): p_em' = theta' S p_em + J q', checked by differentiating FK along a
// random motion of the platform heading and the joints.
TEST_P(ChainTest, RelativeVelocityIdentityHolds) {
  const Robot robot = make_robot(GetParam(), 0.23);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const State s = random_state(robot, rng);
    const double w = u(rng), v = u(rng);
    VecQ qd(robot.n);
    for (int i = 0; i < robot.n; ++i) qd[i] = u(rng);
    auto at = [&](double t) {
      State x = s;
      x.theta += w * t;
      x.x += v * t * std::cos(s.theta);  // straight line: the p_m motion cancels in p_em
      x.y += v * t * std::sin(s.theta);
      x.q += t * qd;
      Kinematics k;
      compute_kinematics(robot, x, k);
      return k.p_em;
    };
    const double h = 1e-6;
    const Vec2 fd = (at(h) - at(-h)) / (2 * h);
    Kinematics k;
    compute_kinematics(robot, s, k);
    const Vec2 model = w * perp(k.p_em) + k.J * qd;
    EXPECT_NEAR(fd.x(), model.x(), 1e-6);
    EXPECT_NEAR(fd.y(), model.y(), 1e-6);
  }
}

TEST_P(ChainTest, PseudoInverseNormMatchesSvd) {
  const Robot robot = make_robot(GetParam(), 0.1);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const State s = random_state(robot, rng);
    Kinematics k;
    compute_kinematics(robot, s, k);
    const Eigen::MatrixXd J = k.J;
    if (robot.n < 2) continue;
    // sigma_i(J)^2 = sigma_i(J J^T): a Jacobi SVD of the 2x2 product (a
    // fixed-size SVD: one of a dynamic 2xn J costs the sanitizer build over
    // 20 s to compile, for the same check).
    const Eigen::Matrix2d JJt = J * J.transpose();
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(JJt);
    const double smin = std::sqrt(svd.singularValues()(1));
    EXPECT_NEAR(k.jpinv(), 1.0 / smin, 1e-9 * std::max(1.0, 1.0 / smin));
    // And as the operator norm of J^T (J J^T)^-1: sigma_max(P)^2 is the
    // largest singular value of the 2x2 P^T P.
    const Eigen::MatrixXd pinv = J.transpose() * JJt.inverse();
    const Eigen::Matrix2d PtP = pinv.transpose() * pinv;
    EXPECT_NEAR(k.jpinv(), std::sqrt(Eigen::JacobiSVD<Eigen::Matrix2d>(PtP).singularValues()(0)), 1e-7 * k.jpinv());
  }
}

// The rotation series of compute_kinematics_near agrees with fresh sines and
// cosines to rounding, and it falls back for large rotations.
TEST_P(ChainTest, NearbyKinematicsMatchFreshOnes) {
  const Robot robot = make_robot(GetParam(), 0.12);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const State from = random_state(robot, rng);
    const double scale = trial % 4 == 0 ? 0.5 : 2e-3;  // some beyond the series' range
    State to = from;
    to.x += scale * u(rng);
    to.y += scale * u(rng);
    to.theta += scale * u(rng);
    for (int i = 0; i < robot.n; ++i) to.q[i] += scale * u(rng);
    Kinematics a, b, fresh;
    compute_kinematics(robot, from, a);
    compute_kinematics_near(robot, from, a, to, b);
    compute_kinematics(robot, to, fresh);
    EXPECT_LT((b.p_e - fresh.p_e).norm(), 1e-14);
    EXPECT_LT((b.J - fresh.J).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(b.sigma_min_sq, fresh.sigma_min_sq, 1e-13);
    EXPECT_NEAR(b.align, fresh.align, 1e-14);
    EXPECT_EQ(b.d_feas, fresh.d_feas);
    for (int i = 0; i < robot.n; ++i) EXPECT_LT((b.link_dir[i] - fresh.link_dir[i]).norm(), 4e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Chains, ChainTest,
    ::testing::Values(std::vector<JointType>{JointType::Revolute, JointType::Revolute, JointType::Revolute},
                      std::vector<JointType>{JointType::Revolute, JointType::Prismatic},
                      std::vector<JointType>{JointType::Revolute, JointType::Prismatic, JointType::Revolute,
                                             JointType::Revolute},
                      std::vector<JointType>{JointType::Revolute, JointType::Revolute, JointType::Prismatic,
                                             JointType::Revolute, JointType::Prismatic}));

TEST(Kinematics, ThreeRStretchedIsSingular) {
  Robot robot = make_robot({JointType::Revolute, JointType::Revolute, JointType::Revolute}, 0.0);
  State s;
  s.q = VecQ::Zero(3);
  Kinematics k;
  compute_kinematics(robot, s, k);
  EXPECT_TRUE(std::isinf(k.jpinv()) || k.jpinv() > 1e7);
  // Along the heading, the EE sits at the sum of the link lengths.
  EXPECT_NEAR(k.p_e.x(), 0.3 + 0.4 + 0.5, 1e-12);
  EXPECT_NEAR(k.align, 1.2, 1e-12);
}

TEST(Kinematics, NearSingularNormKeepsItsDigits) {
  // The PR arm with no fixed lengths: J = [q2 S u, u], so ||J^+|| = 1 / q2
  // exactly for q2 < 1, down to q2 = 1e-12 where a c - b^2 has cancelled
  // away every digit of sigma_min^2 = q2^2. And a 3R arm near its straight
  // singularity, against an SVD.
  Robot pr = make_robot({JointType::Revolute, JointType::Prismatic}, 0.0);
  pr.joints[0].length = pr.joints[1].length = 0.0;
  State s;
  s.theta = 0.4;
  s.q = VecQ::Zero(2);
  Kinematics k;
  for (double q2 : {1e-3, 1e-6, 1e-9, 1e-12, -1e-9}) {
    s.q << 0.7, q2;
    compute_kinematics(pr, s, k);
    EXPECT_NEAR(k.jpinv() * std::abs(q2), 1.0, 1e-9) << "q2 = " << q2;
  }
  Robot three = make_robot({JointType::Revolute, JointType::Revolute, JointType::Revolute}, 0.0);
  s.q = VecQ::Zero(3);
  for (double q3 : {1e-4, 1e-6}) {
    s.q << 0.2, 0.0, q3;
    compute_kinematics(three, s, k);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(k.J));
    EXPECT_NEAR(k.jpinv() * svd.singularValues()(1), 1.0, 1e-6) << "q3 = " << q3;
  }
}

TEST(Kinematics, AxleOffsetPlacesFirstJointSideways) {
  Robot robot = make_robot({JointType::Revolute}, 0.5);
  State s;
  s.theta = std::numbers::pi / 2;  // heading +y: R e2 = (-1, 0)
  s.q = VecQ::Zero(1);
  Kinematics k;
  compute_kinematics(robot, s, k);
  EXPECT_NEAR(k.p_j.x(), -0.5, 1e-12);
  EXPECT_NEAR(k.p_j.y(), 0.0, 1e-12);
  EXPECT_NEAR(k.p_e.x(), -0.5, 1e-12);
  EXPECT_NEAR(k.p_e.y(), 0.3, 1e-12);
}

TEST(FeasibleDistance, BoxLimitsHandWorked) {
  Robot robot = make_robot({JointType::Revolute, JointType::Revolute, JointType::Revolute}, 0.0);
  VecQ q(3);
  q << 100.0, 1.5, -0.25;  // q1 is unconstrained; q2 is 0.5 from max 2; q3 1.75 from min -2
  EXPECT_DOUBLE_EQ(feasible_distance(robot, q), 0.5);
  q << 0.0, 2.5, 0.0;  // outside: negative distance
  EXPECT_DOUBLE_EQ(feasible_distance(robot, q), -0.5);
}

TEST(FeasibleDistance, LinearConstraintsHandWorked) {
  Robot robot = make_robot({JointType::Revolute, JointType::Revolute, JointType::Revolute}, 0.0);
  robot.A.resize(1, 3);
  robot.A << 0.0, 1.0, 1.0;  // q2 + q3 <= 1
  robot.b.resize(1);
  robot.b << 1.0;
  VecQ q(3);
  q << 0.0, 0.2, 0.3;  // distance to the plane q2 + q3 = 1 is 0.5 / sqrt(2)
  EXPECT_NEAR(feasible_distance(robot, q), 0.5 / std::sqrt(2.0), 1e-15);
  q << 0.0, 1.9, -1.9;  // the box is closer now: 0.1 from q2 <= 2
  EXPECT_NEAR(feasible_distance(robot, q), 0.1, 1e-12);
}

TEST(FeasibleDistance, NoLimitsIsInfinite) {
  Robot robot = make_robot({JointType::Revolute}, 0.0);
  VecQ q(1);
  q << 3.0;
  EXPECT_TRUE(std::isinf(feasible_distance(robot, q)));
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5), -0.5, 1e-15);
}

}  // namespace
}  // namespace mm

// Kinematics of trees: the operational point against an independent
// forward kinematics (walk from each tip down to the mount), the Jacobian
// against central differences, (5), the rotation series, and the tree rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/model/kinematics.hpp"

namespace mm {
namespace {

constexpr JointType R = JointType::Revolute;
constexpr JointType P = JointType::Prismatic;

struct TreeSpec {
  std::string name;
  std::vector<JointType> types;
  std::vector<int> parents;   // 0-based, -1 for the root
  std::uint32_t ee_tips = 0;  // 0: every tip
};

Robot make_tree(const TreeSpec& t, double offset) {
  Robot r;
  r.n = static_cast<int>(t.types.size());
  r.joint_offset = offset;
  for (int i = 0; i < r.n; ++i) {
    r.joints[i].type = t.types[i];
    r.joints[i].length = 0.25 + 0.07 * i;
    r.parent[i] = t.parents[i];
    if (i > 0) {
      r.joints[i].min = t.types[i] == P ? 0.05 : -2.0;
      r.joints[i].max = t.types[i] == P ? 0.6 : 2.0;
    }
  }
  r.ee_tips = t.ee_tips;
  build_tree(r);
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
  for (int i = 0; i < r.n; ++i) s.q[i] = r.joints[i].type == P ? 0.3 + 0.2 * u(rng) : 1.5 * u(rng);
  return s;
}

// Independent FK of one tip: the joints on the path from the root to joint
// `tip`, collected by walking the parents, then summed root first with
// cos/sin of the accumulated angle (no link_dir, no rotation series).
Vec2 tip_position(const Robot& r, const State& s, int tip) {
  std::vector<int> path;
  for (int j = tip; j >= 0; j = r.parent[j]) path.insert(path.begin(), j);
  Vec2 p(s.x - r.joint_offset * std::sin(s.theta), s.y + r.joint_offset * std::cos(s.theta));
  double angle = s.theta;
  for (int j : path) {
    const Joint& joint = r.joints[j];
    if (joint.type == R) angle += s.q[j];
    const double ext = joint.type == R ? joint.length : joint.length + s.q[j];
    p += ext * Vec2(std::cos(angle), std::sin(angle));
  }
  return p;
}

// The operational point as documented: the mean of the listed tips, or of
// every joint that no other joint names as its parent.
Vec2 independent_op_point(const Robot& r, const State& s) {
  Vec2 sum = Vec2::Zero();
  int m = 0;
  for (int i = 0; i < r.n; ++i) {
    bool leaf = true;
    for (int c = 0; c < r.n; ++c) leaf = leaf && r.parent[c] != i;
    const bool listed = r.ee_tips != 0 ? ((r.ee_tips >> i) & 1u) != 0 : leaf;
    if (!listed) continue;
    sum += tip_position(r, s, i);
    ++m;
  }
  return sum / m;
}

class TreeTest : public ::testing::TestWithParam<TreeSpec> {};

TEST_P(TreeTest, OperationalPointMatchesIndependentFk) {
  const Robot robot = make_tree(GetParam(), 0.15);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(robot, rng);
    Kinematics k;
    compute_kinematics(robot, s, k);
    EXPECT_LT((k.p_e - independent_op_point(robot, s)).norm(), 1e-13);
    EXPECT_LT((k.f - (k.p_e - k.p_j)).norm(), 1e-15);
    for (int i = 0; i < robot.n; ++i) {
      EXPECT_LT((k.link_end[i] - tip_position(robot, s, i)).norm(), 1e-13) << "link " << i;
      // Each joint sits at its parent's link end.
      const Vec2 origin = robot.parent[i] < 0 ? k.p_j : k.link_end[robot.parent[i]];
      EXPECT_EQ(k.points[i], origin) << "joint " << i;
    }
  }
}

TEST_P(TreeTest, JacobianMatchesCentralDifferences) {
  const Robot robot = make_tree(GetParam(), -0.2);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(robot, rng);
    Kinematics k;
    compute_kinematics(robot, s, k);
    const double h = 1e-6;
    for (int i = 0; i < robot.n; ++i) {
      State sp = s, sm = s;
      sp.q[i] += h;
      sm.q[i] -= h;
      // Differences of the independent FK, so that a wrong tree walk in
      // compute_kinematics cannot cancel out.
      const Vec2 fd = (independent_op_point(robot, sp) - independent_op_point(robot, sm)) / (2 * h);
      EXPECT_NEAR(fd.x(), k.J(0, i), 1e-7) << "joint " << i;
      EXPECT_NEAR(fd.y(), k.J(1, i), 1e-7) << "joint " << i;
    }
    const Mat2 jjt = k.J * k.J.transpose();
    EXPECT_LT((jjt - k.JJt).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// (5): p_em' = theta' S p_em + J q' along a random motion.
TEST_P(TreeTest, RelativeVelocityIdentityHolds) {
  const Robot robot = make_tree(GetParam(), 0.23);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const State s = random_state(robot, rng);
    const double w = u(rng);
    VecQ qd(robot.n);
    for (int i = 0; i < robot.n; ++i) qd[i] = u(rng);
    auto at = [&](double t) {
      State x = s;
      x.theta += w * t;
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

// The heading carry of compute_kinematics_near follows each branch.
TEST_P(TreeTest, NearbyKinematicsMatchFreshOnes) {
  const Robot robot = make_tree(GetParam(), 0.12);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const State from = random_state(robot, rng);
    const double scale = trial % 4 == 0 ? 0.5 : 2e-3;
    State to = from;
    to.theta += scale * u(rng);
    for (int i = 0; i < robot.n; ++i) to.q[i] += scale * u(rng);
    Kinematics a, b, fresh;
    compute_kinematics(robot, from, a);
    compute_kinematics_near(robot, from, a, to, b);
    compute_kinematics(robot, to, fresh);
    EXPECT_LT((b.p_e - fresh.p_e).norm(), 1e-14);
    EXPECT_LT((b.J - fresh.J).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(b.sigma_min_sq, fresh.sigma_min_sq, 1e-13);
    for (int i = 0; i < robot.n; ++i) {
      EXPECT_LT((b.link_dir[i] - fresh.link_dir[i]).norm(), 4e-15) << "link " << i;
      EXPECT_LT((b.link_end[i] - fresh.link_end[i]).norm(), 1e-14) << "link " << i;
    }
  }
}

// reach() bounds every column of J and ||f||.
TEST_P(TreeTest, ReachBoundsColumnsAndF) {
  const Robot robot = make_tree(GetParam(), 0.0);
  std::mt19937 rng(19);
  for (int trial = 0; trial < 100; ++trial) {
    Kinematics k;
    compute_kinematics(robot, random_state(robot, rng), k);
    EXPECT_LE(k.f_norm(), robot.reach() + 1e-12);
    for (int i = 0; i < robot.n; ++i) EXPECT_LE(k.J.col(i).norm(), robot.reach() + 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Trees, TreeTest,
                         ::testing::Values(
                             // Fig. 2: a torso and two 2-joint arms, the op point between the hands.
                             TreeSpec{"dual_arm", {R, R, R, R, R}, {-1, 0, 1, 0, 3}, 0},
                             // The same with prismatic forearms and a third, idle branch left out of the op point.
                             TreeSpec{"dual_prismatic", {R, R, P, R, P, R}, {-1, 0, 1, 0, 3, 0}, (1u << 2) | (1u << 4)},
                             // Three branches from joint 2, one of them a single link.
                             TreeSpec{"three_branches", {R, R, R, R, P, R, R}, {-1, 0, 1, 1, 3, 1, 5}, 0},
                             // One tip of a tree: only its path moves p_e.
                             TreeSpec{"one_tip", {R, R, R, R}, {-1, 0, 1, 0}, 1u << 2},
                             // A chain written as a tree.
                             TreeSpec{"chain", {R, P, R}, {-1, 0, 1}, 1u << 2}),
                         [](const ::testing::TestParamInfo<TreeSpec>& info) { return info.param.name; });

// A single op tip: joints off its path do not move p_e, and p_e is the
// chain's along that path.
TEST(TreeKinematics, OneTipIsItsChain) {
  const Robot tree = make_tree({"t", {R, R, R, R}, {-1, 0, 1, 0}, 1u << 2}, 0.1);
  Robot chain = make_tree({"c", {R, R, R}, {-1, 0, 1}, 0}, 0.1);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = random_state(tree, rng);
    State sc = s;
    sc.q = s.q.head(3);
    Kinematics kt, kc;
    compute_kinematics(tree, s, kt);
    compute_kinematics(chain, sc, kc);
    EXPECT_LT((kt.p_e - kc.p_e).norm(), 1e-14);
    EXPECT_LT((kt.J.leftCols(3) - kc.J).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ(kt.J.col(3).norm(), 0.0);
  }
}

// Two mirrored arms hanging from the torso, hands at a and b: p_e is the
// midpoint, and the columns of the arm joints are half of each hand's.
TEST(TreeKinematics, DualArmHandWorked) {
  Robot r = make_tree({"d", {R, R, R}, {-1, 0, 0}, 0}, 0.0);
  r.joints[0].length = 0.5;
  r.joints[1].length = 0.4;
  r.joints[2].length = 0.4;
  build_tree(r);
  State s;
  s.q = VecQ::Zero(3);
  s.q << 0.0, 1.5707963267948966, -1.5707963267948966;  // arms straight up and down
  Kinematics k;
  compute_kinematics(r, s, k);
  EXPECT_LT((k.link_end[1] - Vec2(0.5, 0.4)).norm(), 1e-15);
  EXPECT_LT((k.link_end[2] - Vec2(0.5, -0.4)).norm(), 1e-15);
  EXPECT_LT((k.p_e - Vec2(0.5, 0.0)).norm(), 1e-15);
  // Joint 2 swings the upper hand about (0.5, 0): S (0, 0.4) / 2 = (-0.2, 0).
  EXPECT_NEAR(k.J(0, 1), -0.2, 1e-15);
  EXPECT_NEAR(k.J(1, 1), 0.0, 1e-15);
  // The torso swings the midpoint about p_j: S (0.5, 0) = (0, 0.5).
  EXPECT_NEAR(k.J(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(k.J(1, 0), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(r.reach(), 0.9);
  EXPECT_TRUE(r.is_tip(1) && r.is_tip(2) && !r.is_tip(0));
  EXPECT_FALSE(r.is_serial());
}

Robot with_parents(std::vector<int> parents) {
  Robot r;
  r.n = static_cast<int>(parents.size());
  for (int i = 0; i < r.n; ++i) r.parent[i] = parents[i];
  return r;
}

TEST(CheckTree, AcceptsChainsAndTrees) {
  EXPECT_FALSE(check_tree(with_parents({-1, 0, 1, 2})).has_value());
  EXPECT_FALSE(check_tree(with_parents({-1, 0, 1, 0, 3})).has_value());
  EXPECT_TRUE(with_parents({-1, 0, 1}).is_serial());
}

TEST(CheckTree, NamesTheJointAndTheRule) {
  struct Case {
    std::vector<int> parents;
    int joint;
    std::string words;
  };
  const std::vector<Case> cases = {
      {{-1, 0, 5}, 2, "joint 3: parent 6 does not exist"},
      {{-1, 0, -1}, 2, "joint 3: parent 0 does not exist"},
      {{-1, 0, 3, 2}, 2, "joint 3: the parents form a cycle (3 -> 4 -> 3)"},
      {{-1, 1}, 1, "joint 2: the parents form a cycle (2 -> 2)"},
      {{-1, 2, 0}, 1, "joint 2: parent 3 must be listed before it"},
      {{0, 0}, 0, "joint 1 is the root"},
  };
  for (const Case& c : cases) {
    const auto e = check_tree(with_parents(c.parents));
    ASSERT_TRUE(e.has_value()) << c.words;
    EXPECT_EQ(e->joint, c.joint) << c.words;
    EXPECT_NE(e->message.find(c.words), std::string::npos) << e->message;
  }
}

}  // namespace
}  // namespace mm

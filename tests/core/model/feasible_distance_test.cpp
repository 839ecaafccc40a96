// d(q, F^c) for a general polytope F = {A q <= b} (with box limits too):
// against an independent per-half-space computation, against a witness on
// the boundary at that distance (so d(q, F^c) is no larger), and against
// brute force: rays in random directions, each bisected on membership in
// F, leave F no nearer than d, and the nearest of many comes within 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/model/robot.hpp"
#include "core/io/scenario_loader.hpp"

namespace mm {
namespace {

// Membership by the definition: every row and every box limit holds.
bool in_f(const Robot& r, const VecQ& x) {
  for (int k = 0; k < r.num_constraints(); ++k) {
    double ax = 0.0;
    for (int j = 0; j < r.n; ++j) ax += r.A(k, j) * x[j];
    if (ax > r.b[k]) return false;
  }
  for (int i = 0; i < r.n; ++i) {
    if (x[i] < r.joints[i].min || x[i] > r.joints[i].max) return false;
  }
  return true;
}

// The distance to each half-space's complement, with plain loops.
struct Nearest {
  double d = INFINITY;
  VecQ normal;  // unit outward normal of the nearest face
};
Nearest nearest_face(const Robot& r, const VecQ& q) {
  Nearest out;
  out.normal = VecQ::Zero(r.n);
  for (int k = 0; k < r.num_constraints(); ++k) {
    double ax = 0.0, norm2 = 0.0;
    for (int j = 0; j < r.n; ++j) {
      ax += r.A(k, j) * q[j];
      norm2 += r.A(k, j) * r.A(k, j);
    }
    const double d = (r.b[k] - ax) / std::sqrt(norm2);
    if (d < out.d) {
      out.d = d;
      for (int j = 0; j < r.n; ++j) out.normal[j] = r.A(k, j) / std::sqrt(norm2);
    }
  }
  for (int i = 0; i < r.n; ++i) {
    for (double sign : {-1.0, 1.0}) {
      const double limit = sign > 0 ? r.joints[i].max : r.joints[i].min;
      if (!std::isfinite(limit)) continue;
      const double d = sign * (limit - q[i]);
      if (d < out.d) {
        out.d = d;
        out.normal = VecQ::Zero(r.n);
        out.normal[i] = sign;
      }
    }
  }
  return out;
}

// Points of F, drawn uniformly in a box around it by rejection.
std::vector<VecQ> points_in_f(const Robot& r, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<VecQ> out;
  while (static_cast<int>(out.size()) < count) {
    VecQ q(r.n);
    for (int i = 0; i < r.n; ++i) q[i] = u(rng);
    if (in_f(r, q)) out.push_back(q);
  }
  return out;
}

// Distance along unit direction dir at which q + s dir leaves F, by bisection.
double exit_distance(const Robot& r, const VecQ& q, const VecQ& dir) {
  double lo = 0.0, hi = 1.0;
  while (in_f(r, q + hi * dir)) hi *= 2.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (in_f(r, q + mid * dir) ? lo : hi) = mid;
  }
  return lo;
}

class PolytopeDistance : public ::testing::TestWithParam<bool> {
 protected:
  // linear_limits' polytope; with the parameter set, box limits on q2 and
  // q4 cut it too, so that faces of both kinds compete.
  Robot robot() const {
    Robot r = load_scenario_arg("linear_limits").robot;
    if (GetParam()) {
      r.joints[1].min = -1.2;
      r.joints[1].max = 1.5;
      r.joints[3].min = -0.9;
      r.joints[3].max = 1.1;
    }
    return r;
  }
};

TEST_P(PolytopeDistance, MatchesNearestHalfSpace) {
  const Robot r = robot();
  std::mt19937 rng(1);
  for (const VecQ& q : points_in_f(r, 2000, rng)) {
    EXPECT_NEAR(feasible_distance(r, q), nearest_face(r, q).d, 1e-14);
  }
  // Outside F it is negative.
  VecQ far = VecQ::Zero(r.n);
  far[2] = 3.0;
  EXPECT_LT(feasible_distance(r, far), 0.0);
}

// A point of the boundary at distance d: q moved by d along the nearest
// face's normal lies on that face, and a hair further is outside F.
TEST_P(PolytopeDistance, BoundaryWitnessAtThatDistance) {
  const Robot r = robot();
  std::mt19937 rng(2);
  for (const VecQ& q : points_in_f(r, 500, rng)) {
    const double d = feasible_distance(r, q);
    const VecQ n = nearest_face(r, q).normal;
    EXPECT_NEAR(feasible_distance(r, q + d * n), 0.0, 1e-12);
    EXPECT_FALSE(in_f(r, q + (d + 1e-9) * n));
  }
}

// Brute force: no ray leaves F before d, and the best of many random
// directions leaves it within 2 % of d.
TEST_P(PolytopeDistance, RaysLeaveNoNearerThanD) {
  const Robot r = robot();
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  for (const VecQ& q : points_in_f(r, 10, rng)) {
    const double d = feasible_distance(r, q);
    double nearest = INFINITY;
    for (int ray = 0; ray < 5000; ++ray) {
      VecQ dir(r.n);
      dir[0] = 0.0;  // q1 enters no constraint: its direction only wastes rays
      for (int i = 1; i < r.n; ++i) dir[i] = gauss(rng);
      dir.normalize();
      const double s = exit_distance(r, q, dir);
      ASSERT_GE(s, d - 1e-12) << "a ray leaves F before d";
      nearest = std::min(nearest, s);
    }
    EXPECT_LT(nearest, 1.02 * d);
  }
}

INSTANTIATE_TEST_SUITE_P(Polytopes, PolytopeDistance, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "polytope_and_box" : "polytope";
                         });

}  // namespace
}  // namespace mm

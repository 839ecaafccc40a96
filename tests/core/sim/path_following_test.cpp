// Paths (Remark 3): the figure-8's geometry and arc-length parametrisation,
// the stop at the end of an open path, and whole runs of the shipped path
// scenarios with every guarantee checked and s frozen outside e.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/model/kinematics.hpp"
#include "core/util/input_error.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/path/reference.hpp"
#include "core/sim/robot_monitor.hpp"
#include "core/sim/simulation.hpp"
#include "support/guarantee_checker.hpp"

namespace mm {
namespace {

Path figure8(double size, double angle, double laps) {
  Path p;
  p.kind = PathKind::Lemniscate;
  p.center = Vec2(0.3, -0.2);
  p.size = size;
  p.angle = angle;
  p.laps = laps;
  p.prepare();
  return p;
}

// Gerono's curve in its own frame satisfies x^4 = a^2 (x^2 - y^2).
TEST(Lemniscate, PointsLieOnGeronosCurve) {
  const Path p = figure8(0.8, 0.7, 0.0);
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (double u = 0.0; u < 12.0; u += 0.0137) {
    const Vec2 w = sample_path(p, u).p - p.center;
    const double x = c * w.x() + s * w.y(), y = -s * w.x() + c * w.y();  // rotate back
    EXPECT_NEAR(std::pow(x, 4), 0.64 * (x * x - y * y), 1e-12) << "s = " << u;
  }
}

// The lap length against a fine chord sum of the curve (independent of the
// table), and s is arc length: |dp/ds| = 1, and the tangent is dp/ds.
TEST(Lemniscate, IsParametrisedByArcLength) {
  const double a = 0.8;
  double chords = 0.0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * std::numbers::pi * i / n, t1 = 2 * std::numbers::pi * (i + 1) / n;
    chords +=
        std::hypot(a * (std::sin(t1) - std::sin(t0)), a * (std::sin(t1) * std::cos(t1) - std::sin(t0) * std::cos(t0)));
  }
  const Path p = figure8(a, 0.0, 0.0);
  EXPECT_NEAR(p.total_length(), chords, 1e-9);
  const double h = 1e-5;
  for (double u = 0.0; u < p.total_length(); u += 0.0213) {
    const RefSample r = sample_path(p, u);
    const Vec2 d = (sample_path(p, u + h).p - sample_path(p, u - h).p) / (2 * h);
    EXPECT_NEAR(d.norm(), 1.0, 1e-7) << "s = " << u;
    EXPECT_LT((d - r.tangent).norm(), 1e-7) << "s = " << u;
    EXPECT_FALSE(r.finished);
  }
}

// Smooth: the tangent turns no faster than the curve's largest curvature,
// computed here from Gerono's derivatives, max |x'y'' - y'x''| / |p'|^3 over
// a fine grid of t (about 4.79 / a, on the inner bends of the lobes): no
// corner anywhere, and the sweep does reach that curvature.
TEST(Lemniscate, HasNoCorners) {
  const double a = 0.5;
  double kappa_max = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double t = 2 * std::numbers::pi * i / 200000;
    const double xp = a * std::cos(t), yp = a * std::cos(2 * t);
    const double xpp = -a * std::sin(t), ypp = -2 * a * std::sin(2 * t);
    kappa_max = std::max(kappa_max, std::abs(xp * ypp - yp * xpp) / std::pow(xp * xp + yp * yp, 1.5));
  }
  const Path p = figure8(a, 0.3, 0.0);
  const double h = 1e-4;
  double worst = 0.0;
  for (double u = 0.0; u < p.total_length(); u += h) {
    worst = std::max(worst, (sample_path(p, u + h).tangent - sample_path(p, u).tangent).norm() / h);
  }
  EXPECT_LT(worst, kappa_max * (1 + 1e-3));
  EXPECT_GT(worst, kappa_max * 0.99);
}

// An open path stops over its last stop_length() metres: the tangent (the
// reference's velocity over ds/dt) falls continuously to 0, the point ends
// exactly at the end of the geometry, and finished is set from end_s() on.
TEST(OpenPath, ComesToRestAtItsEnd) {
  Path circle;
  circle.kind = PathKind::Circle;
  circle.center = Vec2(1.0, 2.0);
  circle.radius = 0.5;
  circle.start_angle = 0.4;
  circle.laps = 1.5;
  circle.prepare();
  const double total = 1.5 * 2 * std::numbers::pi * 0.5;
  EXPECT_DOUBLE_EQ(circle.open_length(), total);
  EXPECT_DOUBLE_EQ(circle.stop_length(), 0.1);
  EXPECT_DOUBLE_EQ(circle.end_s(), total + 0.1);
  const Vec2 end =
      circle.center + 0.5 * Vec2(std::cos(0.4 + 3 * std::numbers::pi), std::sin(0.4 + 3 * std::numbers::pi));
  const double h = 1e-6;
  double last_speed = 1.0;
  for (double s = total - 0.2; s < total + 0.1; s += 1e-3) {
    const RefSample r = sample_path(circle, s);
    EXPECT_FALSE(r.finished) << s;
    const Vec2 d = (sample_path(circle, s + h).p - sample_path(circle, s - h).p) / (2 * h);
    EXPECT_LT((d - r.tangent).norm(), 1e-5) << "s = " << s;
    EXPECT_LE(r.tangent.norm(), last_speed + 1e-12);
    EXPECT_LE(last_speed - r.tangent.norm(), 1e-3 / 0.2 + 1e-9);  // linear fall over 2 L = 0.2 m of s
    last_speed = r.tangent.norm();
  }
  EXPECT_LT(last_speed, 0.01);
  for (double s : {circle.end_s() + 1e-12, total + 1.0}) {
    const RefSample r = sample_path(circle, s);
    EXPECT_TRUE(r.finished);
    EXPECT_LT((r.p - end).norm(), 1e-12);
    EXPECT_EQ(r.tangent.norm(), 0.0);
  }
}

// A whole run of a path scenario. At every step: the guarantee checker, and
// s, which may change over a step only if that step starts in e or in the
// first half of a transition out of e (Remark 3). The checker's own clock
// of the transition is kept here from the mode sequence.
struct PathRun {
  testing::GuaranteeChecker check;
  RobotSummary summary;
  double s_end = 0.0;
  long frozen_steps = 0;          // steps that started in m, p or a frozen half of t
  long moved_when_frozen = 0;     // of those, steps over which s changed
  double worst_error_late = 0.0;  // tracking error after reaching the path, recomputed
  explicit PathRun(const Scenario& sc) : check(sc) {}
};

PathRun run_path(const Scenario& sc) {
  PathRun out(sc);
  Simulation sim(sc);
  RobotMonitor monitor;
  out.check.observe(sim);
  monitor.observe(sim);
  double t_enter = 0.0;
  Mode last = sim.mode().mode;
  Mode t_from = Mode::E;
  bool reached = false;
  const long steps = std::lround(sc.sim.duration / sc.sim.dt);
  for (long k = 0; k < steps; ++k) {
    const ModeState before = sim.mode();
    const double tau = sim.time() - t_enter;  // time into t at the step's start
    const bool frozen =
        before.mode == Mode::M || before.mode == Mode::P ||
        (before.mode == Mode::T && (t_from != Mode::E || tau >= sc.controller.dtau_t + 0.5 * sc.sim.dt));
    const double s0 = sim.path_s();
    sim.step();
    out.check.observe(sim);
    monitor.observe(sim);
    if (frozen) {
      ++out.frozen_steps;
      if (sim.path_s() != s0) ++out.moved_when_frozen;
    }
    if (sim.mode().mode == Mode::T && last != Mode::T) {
      t_enter = sim.time();
      t_from = last;
    }
    last = sim.mode().mode;
    // The error recomputed from the state: fresh FK, the reference at s.
    Kinematics fresh;
    compute_kinematics(sc.robot, sim.state(), fresh);
    const RefSample ref = sample_path(sim.path(), sim.path_s());
    const double err = (fresh.p_e - ref.p).norm();
    if (sim.mode().mode == Mode::E && !ref.finished) {
      if (err <= sc.sim.tolerance) reached = true;
      if (reached) out.worst_error_late = std::max(out.worst_error_late, err);
    }
  }
  out.summary = monitor.summary();
  out.s_end = sim.path_s();
  return out;
}

void expect_path_run(const char* name, bool expect_switching) {
  const Scenario sc = load_scenario_arg(name);
  const PathRun r = run_path(sc);
  EXPECT_TRUE(r.check.violations().empty()) << name << ": " << r.check.report();
  EXPECT_EQ(r.moved_when_frozen, 0) << name << ": s advanced outside e";
  if (expect_switching) {
    EXPECT_GT(r.frozen_steps, 100) << name << ": the run should leave e";
  }
  EXPECT_TRUE(r.summary.converged) << name;
  EXPECT_GE(r.s_end, sc.path.end_s()) << name << ": the path was not finished";
  ASSERT_GT(r.summary.track_steps_e, 1000) << name;
  EXPECT_NEAR(r.summary.track_max_e, r.worst_error_late, 1e-9) << name;
}

TEST(PathScenarios, CircleKeepsEveryGuaranteeFreezesSOutsideEAndConverges) { expect_path_run("path_circle", true); }

TEST(PathScenarios, Figure8KeepsEveryGuaranteeFreezesSOutsideEAndConverges) { expect_path_run("path_figure8", false); }

// The new path keys are checked like the others: the key named, the rule said.
// A polyline's tangent eases through each corner: sampled every 0.1 mm of
// s it never turns faster than |t_in - t_out| / (2 b) per metre, with the
// blend b = 5 cm, including the loop's closing vertex; away from the
// corners it is the segment's unit direction.
TEST(Polyline, TangentIsLipschitzThroughCorners) {
  Path p;
  p.kind = PathKind::Polyline;
  p.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0.3, 0.2)};
  p.loop = true;
  p.speed = 0.2;
  p.prepare();
  const double ds = 1e-4, b = 0.05;
  double worst = 0.0;
  Vec2 last = sample_path(p, 0.0).tangent;
  for (double s = ds; s < 2 * p.total_length(); s += ds) {
    const Vec2 t = sample_path(p, s).tangent;
    worst = std::max(worst, (t - last).norm() / ds);
    last = t;
  }
  // The sharpest corner turns by 180 - 48.8 degrees: |t_in - t_out| < 2.
  EXPECT_LE(worst, 2.0 / (2 * b) + 1e-6);
  EXPECT_GT(worst, 0.5 / (2 * b)) << "no corner was sampled";
  EXPECT_NEAR(sample_path(p, 0.5).tangent.x(), 1.0, 1e-12);
  EXPECT_NEAR(sample_path(p, 1.5).tangent.y(), 1.0, 1e-12);
}

// A whole run along a polyline with sharp corners keeps every guarantee
// under the checker, continuity within L dt included.
TEST(Polyline, RunThroughCornersKeepsControlsContinuous) {
  // The paper's robot with its [target] replaced by a polyline from p_e(0).
  std::string text(default_scenario_text());
  const std::size_t at = text.find("[target]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("[target]").size(),
               "[path]\ntype = \"polyline\"\npoints = [[2.0, 2.0], [1.6, 2.0], [1.6, 1.6], [1.9, 1.3]]\n"
               "speed = 0.2\n[unused_target]");
  const std::size_t t0 = text.find("[unused_target]");
  const std::size_t t1 = text.find("\n[", t0 + 1);
  text.erase(t0, t1 - t0);
  const Scenario sc = load_scenario_text(text, "<polyline>");
  const PathRun r = run_path(sc);
  EXPECT_TRUE(r.check.violations().empty()) << r.check.report();
  EXPECT_GT(r.summary.track_steps_e, 1000);
}

// Through the first half of e -> t the e law is scaled by g and its
// feed-forward divided by g, so the EE keeps pace with the reference, which
// slows with the path rate: their velocities differ by the feedback on a
// small error only. Without the division the EE would move at g times the
// reference's speed (0.05 m/s behind at g = 1/2 on path_circle).
TEST(PathScenarios, EEKeepsPaceWithTheReferenceAsETRampsDown) {
  const Scenario sc = load_scenario_arg("path_circle");
  Simulation sim(sc);
  const double dt = sc.sim.dt;
  double worst = 0.0;
  long counted = 0;
  for (int k = 0; k < 60000; ++k) {
    const ModeState before = sim.mode();
    const Vec2 ee0 = sim.kinematics().p_e;
    const Vec2 ref0 = sample_path(sim.path(), sim.path_s()).p;
    const double err0 = sim.tracking_error();
    sim.step();
    const bool ramp_down =
        before.mode == Mode::T && before.from == Mode::E && before.t_step < sim.controller().half_steps() - 1;
    if (!ramp_down || err0 > 2 * sc.sim.tolerance) continue;
    const Vec2 v_ee = (sim.kinematics().p_e - ee0) / dt;
    const Vec2 v_ref = (sample_path(sim.path(), sim.path_s()).p - ref0) / dt;
    worst = std::max(worst, (v_ee - v_ref).norm());
    ++counted;
  }
  ASSERT_GT(counted, 20) << "no e -> t ramp-down on the path";
  EXPECT_LT(worst, 0.01) << "m/s";
}

TEST(PathKeys, BadLemniscateAndLapsKeysAreRefusedNamingTheKey) {
  struct Case {
    std::vector<Override> sets;
    std::string key, mentions;
  };
  const std::vector<Case> cases = {
      {{{"path.size", "0.001"}}, "path.size", ">= 0.01"},
      {{{"path.size", "-1.0"}}, "path.size", "> 0"},
      {{{"path.laps", "-1.0"}}, "path.laps", "> 0"},
      {{{"path.laps", "1e9"}}, "path.laps", "<= 1e6"},
      {{{"path.center", "[0.0, inf]"}}, "path.center.1", "finite"},
      {{{"path.radius", "1.0"}}, "path.radius", "a lemniscate path"},
      {{{"path.type", "\"lemniscat\""}}, "path.type", "did you mean 'lemniscate'"},
  };
  for (const Case& c : cases) {
    try {
      load_scenario_arg("path_figure8", c.sets);
      ADD_FAILURE() << c.sets.front().key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
    }
  }
  // laps on a circle: accepted, and it makes the path open.
  const Scenario sc = load_scenario_arg("path_circle", {{"path.laps", "2.0"}});
  EXPECT_TRUE(sc.path.open());
  EXPECT_DOUBLE_EQ(sc.path.open_length(), 2 * 2 * std::numbers::pi * sc.path.radius);
}

}  // namespace
}  // namespace mm

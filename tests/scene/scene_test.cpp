// The draw list against the model it pictures: every shape that stands for
// a quantity (link, joint range, EE, target, path, ghost, ellipse, grid,
// scale bar, world bodies) is checked against that quantity computed
// independently, plus the camera maths and the no-allocation promise.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "scene/camera_fit.hpp"
#include "scene/grid.hpp"
#include "scene/history.hpp"
#include "scene/markers.hpp"
#include "scene/notation.hpp"
#include "scene/overlay.hpp"
#include "scene/palette.hpp"
#include "scene/robot_shapes.hpp"
#include "scene/scene_builder.hpp"

// Counts heap allocations while g_counting is set (operator new only: the
// scene's containers and strings allocate through it).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace mm::scene {
namespace {

constexpr double kTol = 1e-6;  // [m]: positions go through float

bool near(const P2& p, const Vec2& v, double tol = kTol) {
  return std::abs(p.x - v.x()) <= tol && std::abs(p.y - v.y()) <= tol;
}
bool same(const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }
Vec2 v2(const P2& p) { return {p.x, p.y}; }

// A sim with its history, stepped with the history recorded at every step.
struct SimRun {
  explicit SimRun(const Scenario& sc, const HistoryOptions& ho = {}) : sim(sc), hist(sc.sim.dt, ho) {
    hist.record(sim);
  }
  void steps(long n) {
    for (long i = 0; i < n; ++i) {
      sim.step();
      hist.record(sim);
    }
  }
  void until(double t) { steps(std::lround((t - sim.time()) / sim.sim_params().dt)); }
  Scene build(const WorldSnapshot* world = nullptr, const SceneOptions& opt = {}) {
    Scene s;
    build_scene(sim, hist, world, fit_camera(sim, 1280, 720), opt, s);
    return s;
  }
  Simulation sim;
  History hist;
};

std::vector<Capsule> capsules_in(const Scene& s, Layer l) {
  std::vector<Capsule> out;
  for (const Capsule& c : s.capsules) {
    if (c.layer == l) out.push_back(c);
  }
  return out;
}

// The capsule from a to b in layer l, or nullptr.
const Capsule* find_capsule(const Scene& s, Layer l, const Vec2& a, const Vec2& b, double tol = kTol) {
  for (const Capsule& c : s.capsules) {
    if (c.layer == l && near(c.a, a, tol) && near(c.b, b, tol)) return &c;
  }
  return nullptr;
}

const Label* find_label(const Scene& s, const std::string& prefix) {
  for (const Label& l : s.labels) {
    if (l.text.rfind(prefix, 0) == 0) return &l;
  }
  return nullptr;
}

// Links from points[i] to points[i + 1] in the mode colour, and nothing
// else of the link width in Layer::Robot; the EE disc at p_e.
void expect_links_at_fk(SimRun& run) {
  const Scene s = run.build();
  const Kinematics& k = run.sim.kinematics();
  const int n = run.sim.robot_spec().robot.n;
  const float lw = static_cast<float>(run.sim.robot_spec().body.link_width);
  for (int i = 0; i < n; ++i) {
    const Capsule* c = find_capsule(s, Layer::Robot, k.points[i], k.points[i + 1]);
    ASSERT_NE(c, nullptr) << "link " << i;
    EXPECT_EQ(c->width, lw);
    EXPECT_TRUE(same(c->color, mode_color(run.sim.mode().mode))) << "link " << i;
  }
  int links = 0;
  for (const Capsule& c : capsules_in(s, Layer::Robot)) links += c.width == lw;
  EXPECT_EQ(links, n);
  const bool ee = std::any_of(s.discs.begin(), s.discs.end(),
                              [&](const Disc& d) { return d.layer == Layer::Joints && near(d.c, k.p_e); });
  EXPECT_TRUE(ee);
}

TEST(Links, SitAtForwardKinematicsPaper) {
  SimRun run(load_scenario_arg(""));
  run.steps(400);
  expect_links_at_fk(run);
}

TEST(Links, SitAtForwardKinematicsPrismatic) {
  SimRun run(load_scenario_arg("prismatic_4"));
  run.steps(300);
  expect_links_at_fk(run);
}

TEST(Links, TakeTheTransitionColourAndTheOverlaySaysWhich) {
  SimRun run(load_scenario_arg(""));
  while (run.sim.mode().mode != Mode::T && run.sim.time() < 3.0) run.steps(1);
  ASSERT_EQ(run.sim.mode().mode, Mode::T);
  expect_links_at_fk(run);
  const Scene s = run.build();
  const Kinematics& k = run.sim.kinematics();
  EXPECT_TRUE(same(find_capsule(s, Layer::Robot, k.points[0], k.points[1])->color, mode_color(Mode::T)));
  EXPECT_NE(find_label(s, "mode: t (e -> m)"), nullptr);
}

TEST(Target, CrosshairIsCentredOnTheReference) {
  SimRun run(load_scenario_arg(""));
  run.steps(200);
  const Scene s = run.build();
  const Vec2 p = run.sim.reference().p;
  int bars = 0;
  for (const Capsule& c : capsules_in(s, Layer::Markers)) {
    if (!same(c.color, palette::target)) continue;
    ++bars;
    EXPECT_NEAR(0.5 * (c.a.x + c.b.x), p.x(), kTol);
    EXPECT_NEAR(0.5 * (c.a.y + c.b.y), p.y(), kTol);
    EXPECT_NEAR((v2(c.b) - v2(c.a)).norm(), 2 * kCrosshairHalf, kTol);
  }
  EXPECT_EQ(bars, 2);
  const bool ring = std::any_of(s.discs.begin(), s.discs.end(), [&](const Disc& d) {
    return d.layer == Layer::Markers && d.stroke > 0 && near(d.c, p) && same(d.color, palette::target);
  });
  EXPECT_TRUE(ring);
}

TEST(Target, CirclePathIsDrawnAndTheCrosshairFollowsIt) {
  Scenario sc = load_scenario_arg("");
  sc.path.kind = PathKind::Circle;
  sc.path.center = Vec2(0.0, 0.0);
  sc.path.radius = 1.0;
  sc.path.speed = 0.2;
  sc.path.start_angle = 0.5;
  SimRun run(sc);
  run.steps(800);
  ASSERT_GT(run.sim.path_s(), 0.0);  // the reference has moved
  const Scene s = run.build();
  std::vector<Arc> path;
  for (const Arc& a : s.arcs) {
    if (a.layer == Layer::Path) path.push_back(a);
  }
  ASSERT_EQ(path.size(), 1u);
  EXPECT_TRUE(near(path[0].c, Vec2::Zero()));
  EXPECT_FLOAT_EQ(path[0].r, 1.0f);
  EXPECT_NEAR(path[0].a0, 0.5, 1e-6);
  EXPECT_NEAR(path[0].a1 - path[0].a0, 2 * std::numbers::pi, 1e-5);
  const Vec2 p = run.sim.reference().p;
  EXPECT_NEAR(p.norm(), 1.0, 1e-9);
  EXPECT_NE(find_capsule(s, Layer::Markers, p - Vec2(kCrosshairHalf, 0), p + Vec2(kCrosshairHalf, 0)), nullptr);
}

TEST(Target, PolylinePathIsOneCapsulePerSegment) {
  Scenario sc = load_scenario_arg("");
  sc.path.kind = PathKind::Polyline;
  sc.path.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)};
  sc.path.loop = true;
  SimRun run(sc);
  const Scene s = run.build();
  const auto caps = capsules_in(s, Layer::Path);
  ASSERT_EQ(caps.size(), 3u);  // closed: 3 segments
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NE(find_capsule(s, Layer::Path, sc.path.points[i], sc.path.points[(i + 1) % 3]), nullptr) << i;
  }
}

// World angle of the link before joint i, from the state alone.
double prev_angle(const Robot& r, const State& st, int i) {
  double a = st.theta;
  for (int j = 0; j < i; ++j) {
    if (r.joints[j].type == JointType::Revolute) a += st.q[j];
  }
  return a;
}

TEST(Ranges, LimitArcsSpanMinToMaxInWorldAngles) {
  for (const char* name : {"", "prismatic_4"}) {
    SimRun run(load_scenario_arg(name));
    run.steps(500);
    const Scene s = run.build();
    const Robot& r = run.sim.robot_spec().robot;
    const Kinematics& k = run.sim.kinematics();
    const State& st = run.sim.state();
    int expected = 0;
    for (int i = 0; i < r.n; ++i) {
      const Joint& j = r.joints[i];
      if (j.type != JointType::Revolute || !j.has_min() || !j.has_max()) continue;
      ++expected;
      const auto arc = std::find_if(s.arcs.begin(), s.arcs.end(),
                                    [&](const Arc& a) { return a.layer == Layer::Joints && near(a.c, k.points[i]); });
      ASSERT_NE(arc, s.arcs.end()) << name << " joint " << i;
      const double prev = prev_angle(r, st, i);
      EXPECT_NEAR(wrap_angle(arc->a0 - (prev + j.min)), 0.0, 1e-5) << name << " joint " << i;
      EXPECT_NEAR(arc->a1 - arc->a0, j.max - j.min, 1e-5) << name << " joint " << i;
      EXPECT_NEAR(arc->r, limit_arc_radius(run.sim.robot_spec().body), 1e-6);
      // The needle points at prev + q_i.
      const double ra = 1.2 * limit_arc_radius(run.sim.robot_spec().body);
      const Vec2 tip = k.points[i] + ra * Vec2(std::cos(prev + st.q[i]), std::sin(prev + st.q[i]));
      EXPECT_NE(find_capsule(s, Layer::Joints, k.points[i], tip, 1e-5), nullptr) << name << " joint " << i;
    }
    int arcs = 0;
    for (const Arc& a : s.arcs) arcs += a.layer == Layer::Joints;
    EXPECT_EQ(arcs, expected) << name;
    EXPECT_GT(expected, 0);
  }
}

TEST(Ranges, PrismaticStrokeRunsAlongTheAxisFromMinToMax) {
  SimRun run(load_scenario_arg("prismatic_4"));
  run.steps(300);
  const Scene s = run.build();
  const Joint& j = run.sim.robot_spec().robot.joints[1];
  ASSERT_EQ(j.type, JointType::Prismatic);
  const Kinematics& k = run.sim.kinematics();
  const Vec2 d = k.link_dir[1];
  EXPECT_NE(find_capsule(s, Layer::Joints, k.points[1] + (j.length + j.min) * d, k.points[1] + (j.length + j.max) * d),
            nullptr);
}

TEST(Ghosts, ThreePosesAtWholeSecondsMatchTheirForwardKinematics) {
  const Scenario sc = load_scenario_arg("");
  SimRun run(sc);
  std::vector<State> at_seconds;
  for (int sec = 1; sec <= 3; ++sec) {
    run.until(sec);
    at_seconds.push_back(run.sim.state());
  }
  run.until(3.5);
  ASSERT_EQ(run.hist.ghosts().size(), 3u);
  const Scene s = run.build();
  const float lw = static_cast<float>(sc.body.link_width);
  int ghost_links = 0;
  for (const Capsule& c : capsules_in(s, Layer::Ghosts)) ghost_links += c.width == lw;
  EXPECT_EQ(ghost_links, 3 * sc.robot.n);
  for (int g = 0; g < 3; ++g) {
    EXPECT_NEAR(run.hist.ghosts()[g].t, g + 1.0, 1e-9);
    Kinematics k;
    compute_kinematics(sc.robot, at_seconds[g], k);
    for (int i = 0; i < sc.robot.n; ++i) {
      const Capsule* c = find_capsule(s, Layer::Ghosts, k.points[i], k.points[i + 1]);
      ASSERT_NE(c, nullptr) << "ghost " << g << " link " << i;
      EXPECT_TRUE(same(c->color, palette::ghost));
      EXPECT_NEAR(c->color.a, 0.35f, 1e-6);
    }
  }
  // One second on, the oldest ghost is gone: t = 2, 3, 4.
  run.until(4.2);
  ASSERT_EQ(run.hist.ghosts().size(), 3u);
  EXPECT_NEAR(run.hist.ghosts()[0].t, 2.0, 1e-9);
  EXPECT_NEAR(run.hist.ghosts()[2].t, 4.0, 1e-9);
}

TEST(History, TrailIsBoundedAndEndsAtTheEe) {
  HistoryOptions ho;
  ho.trail_seconds = 1.0;
  ho.trail_period = 0.01;
  SimRun run(load_scenario_arg(""), ho);
  run.until(0.5);
  const Kinematics& k = run.sim.kinematics();
  const Scene s = run.build();
  const auto trail = capsules_in(s, Layer::Trail);
  ASSERT_GT(trail.size(), 10u);
  EXPECT_TRUE(near(trail.back().b, k.p_e));
  for (std::size_t i = 1; i < trail.size(); ++i) EXPECT_GE(trail[i].color.a, trail[i - 1].color.a);
  // Fading by age over the trail's 1 s: the first segment starts at t = 0.
  EXPECT_NEAR(trail.front().color.a, 0.9 - 0.75 * 0.5, 1e-6);
  EXPECT_NEAR(trail.back().color.a, 0.9 - 0.75 * 0.01, 1e-6);
  run.until(2.0);
  EXPECT_EQ(run.hist.trail().size(), run.hist.trail().capacity());
  EXPECT_EQ(run.hist.trail().capacity(), 101u);
  EXPECT_NEAR(run.hist.series().back().t, 2.0, 1e-12);
  run.sim.reset();
  run.hist.record(run.sim);  // a reset clears the history
  EXPECT_EQ(run.hist.trail().size(), 1u);
  EXPECT_EQ(run.hist.ghosts().size(), 0u);
}

TEST(History, OldestTrailPointIsTrailSecondsBack) {
  HistoryOptions ho;
  ho.trail_seconds = 1.0;
  SimRun run(load_scenario_arg(""), ho);
  Vec2 at_1s;
  run.until(1.0);
  at_1s = run.sim.kinematics().p_e;
  run.until(2.0);
  EXPECT_LT((run.hist.trail()[0].p - at_1s).norm(), 1e-12);
  EXPECT_NEAR(run.hist.trail()[0].t, 1.0, 1e-12);
}

TEST(Manipulability, AxesAreTheScaledSingularValuesOfJ) {
  for (const char* name : {"", "prismatic_4"}) {
    SimRun run(load_scenario_arg(name));
    run.steps(700);
    SceneOptions opt;
    opt.ellipse_scale = 0.2;
    const Scene s = run.build(nullptr, opt);
    const Kinematics& k = run.sim.kinematics();
    const Eigen::MatrixXd J = k.J;
    // J's left singular vectors and squared singular values are those of
    // the 2x2 J J^T (a fixed-size SVD compiles far faster than a dynamic one).
    const Eigen::Matrix2d JJt = J * J.transpose();
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(JJt, Eigen::ComputeFullU);
    const double s0 = svd.singularValues()(0), s1 = svd.singularValues()(1);
    const Eigen::Vector2d sigma(std::sqrt(s0), std::sqrt(s1));
    ASSERT_EQ(s.ellipses.size(), 2u);  // fill and outline
    for (const Ellipse& e : s.ellipses) {
      EXPECT_TRUE(near(e.c, k.p_e));
      EXPECT_NEAR(e.axes.x, 0.2 * sigma(0), 1e-6) << name;
      EXPECT_NEAR(e.axes.y, 0.2 * sigma(1), 1e-6) << name;
      // The first axis lies along the first left singular vector (either sign).
      const Vec2 u = svd.matrixU().col(0);
      EXPECT_NEAR(std::abs(cross(Vec2(std::cos(e.angle), std::sin(e.angle)), u)), 0.0, 1e-5) << name;
    }
    EXPECT_NEAR(k.jpinv(), 1.0 / sigma(1), 1e-9);
  }
}

// x of the vertical grid lines [m], sorted.
std::vector<double> vertical_lines(const Scene& s) {
  std::vector<double> xs;
  for (const Capsule& c : capsules_in(s, Layer::Grid)) {
    EXPECT_GT(c.pixel_width, 0.0f);
    if (c.a.x == c.b.x) xs.push_back(c.a.x);
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

TEST(Grid, MinorLinesStayAtLeast40PixelsApartAtAnyZoom) {
  SimRun run(load_scenario_arg(""));
  std::vector<double> spacings;
  for (double ppm : {7.0, 120.0, 2500.0}) {
    Camera cam = fit_camera(run.sim, 1280, 720);
    cam.pixels_per_meter = ppm;
    Scene s;
    build_scene(run.sim, run.hist, nullptr, cam, {}, s);
    const std::vector<double> xs = vertical_lines(s);
    ASSERT_GE(xs.size(), 5u) << ppm;
    double gap = INFINITY;
    for (std::size_t i = 1; i < xs.size(); ++i) gap = std::min(gap, xs[i] - xs[i - 1]);
    EXPECT_GE(gap * ppm, 40.0 - 1e-3) << ppm;
    EXPECT_LT(gap * ppm, 200.0) << ppm;  // not coarser than needed
    EXPECT_NEAR(gap, grid_spacing(ppm, 40.0), 1e-4 * gap) << ppm;
    // Every line lies on the grid, inside the viewport.
    for (double x : xs) {
      EXPECT_NEAR(x / gap, std::round(x / gap), 1e-3) << ppm;
      const double px = cam.to_pixels(Vec2(x, 0)).x();
      EXPECT_GE(px, -1.0);
      EXPECT_LE(px, 1281.0);
    }
    spacings.push_back(gap);
  }
  EXPECT_GT(spacings[0], spacings[1]);
  EXPECT_GT(spacings[1], spacings[2]);
}

TEST(Grid, ScaleBarLabelMatchesItsPixelLength) {
  SimRun run(load_scenario_arg(""));
  for (double ppm : {9.0, 137.0, 1800.0}) {
    Camera cam = fit_camera(run.sim, 1280, 720);
    cam.pixels_per_meter = ppm;
    Scene s;
    build_scene(run.sim, run.hist, nullptr, cam, {}, s);
    // The bar: the widest ink rectangle in the bottom-left quarter.
    const ScreenRect* bar = nullptr;
    for (const ScreenRect& r : s.screen_rects) {
      if (!same(r.color, palette::ink) || r.min.y < 360 || r.max.x > 640) continue;
      if (!bar || r.max.x - r.min.x > bar->max.x - bar->min.x) bar = &r;
    }
    ASSERT_NE(bar, nullptr) << ppm;
    const Label* label = nullptr;
    for (const Label& l : s.labels) {
      if (l.screen && l.at.y > 360 && l.text.size() > 2 && l.text.substr(l.text.size() - 2) == " m") label = &l;
    }
    ASSERT_NE(label, nullptr) << ppm;
    const double meters = std::stod(label->text);
    EXPECT_NEAR(bar->max.x - bar->min.x, meters * ppm, 0.01) << label->text;
    EXPECT_LE(bar->max.x - bar->min.x, kScaleBarMaxPx);
    EXPECT_GE(bar->max.x - bar->min.x, kScaleBarMaxPx / 2.5 - 1e-3);  // 1-2-5 steps
    EXPECT_LT(label->at.y, bar->min.y);                               // above the bar
  }
}

TEST(Camera, PixelsAndWorldRoundTrip) {
  Camera cam;
  cam.center = Vec2(1.5, -2.0);
  cam.pixels_per_meter = 87.5;
  for (const Vec2& w : {Vec2(0, 0), Vec2(3.2, -7.1), Vec2(-100.0, 42.0)}) {
    EXPECT_LT((cam.to_world(cam.to_pixels(w)) - w).norm(), 1e-12);
  }
  // The centre maps to the middle of the viewport, y up maps to pixels down.
  EXPECT_LT((cam.to_pixels(cam.center) - Vec2(640, 360)).norm(), 1e-12);
  EXPECT_LT(cam.to_pixels(cam.center + Vec2(0, 1)).y(), 360.0);
}

TEST(Camera, ZoomAboutKeepsThePointUnderTheCursor) {
  Camera cam;
  cam.center = Vec2(0.3, 0.4);
  const Vec2 cursor(200.0, 611.0);
  const Vec2 w = cam.to_world(cursor);
  for (double f : {1.25, 0.5, 3.0}) {
    cam.zoom_about(cursor, f);
    EXPECT_LT((cam.to_world(cursor) - w).norm(), 1e-12);
  }
  EXPECT_NEAR(cam.pixels_per_meter, 120.0 * 1.25 * 0.5 * 3.0, 1e-9);
}

void expect_inside(const Camera& cam, const Vec2& w, const char* what) {
  const Vec2 p = cam.to_pixels(w);
  EXPECT_GE(p.x(), 0.0) << what;
  EXPECT_LE(p.x(), cam.width) << what;
  EXPECT_GE(p.y(), 0.0) << what;
  EXPECT_LE(p.y(), cam.height) << what;
}

TEST(Camera, FitFramesRobotTargetAndPath) {
  Scenario circle = load_scenario_arg("");
  circle.path.kind = PathKind::Circle;
  circle.path.center = Vec2(-1.0, -1.0);
  circle.path.radius = 1.5;
  for (const Scenario& sc : {load_scenario_arg(""), load_scenario_arg("prismatic_4"), circle}) {
    Simulation sim(sc);
    for (auto [w, h] : {std::pair{1280, 720}, std::pair{640, 640}}) {
      const Camera cam = fit_camera(sim, w, h);
      EXPECT_EQ(cam.width, w);
      EXPECT_EQ(cam.height, h);
      EXPECT_GE(cam.pixels_per_meter, kMinPixelsPerMeter);
      EXPECT_LE(cam.pixels_per_meter, kMaxPixelsPerMeter);
      const Kinematics& k = sim.kinematics();
      for (int i = 0; i <= sc.robot.n; ++i) expect_inside(cam, k.points[i], "joint");
      expect_inside(cam, k.p_m, "platform");
      expect_inside(cam, sim.reference().p, "reference");
      if (sc.path.kind == PathKind::Circle) {
        for (double a = 0; a < 6.3; a += 0.1) {
          expect_inside(cam, sc.path.center + sc.path.radius * Vec2(std::cos(a), std::sin(a)), "path");
        }
      }
    }
  }
}

TEST(World, HitWallIsRedAndPropSitsAtItsPose) {
  SimRun run(load_scenario_arg(""));
  run.steps(100);
  WorldSnapshot w;
  PropPose p;
  p.shape = PropShape::Box;
  p.size = Vec2(0.4, 0.2);
  p.position = Vec2(1.5, -0.5);
  p.angle = 0.3;
  p.touching_robot = true;
  w.props.push_back(p);
  WallSpec seg;
  seg.shape = WallShape::Segment;
  seg.from = Vec2(-2, 1);
  seg.to = Vec2(-2, 3);
  WallSpec blk;
  blk.shape = WallShape::Box;
  blk.position = Vec2(3, 0);
  blk.size = Vec2(0.2, 2.0);
  w.walls = {seg, blk};
  w.wall_hit = {true, false};
  w.chassis_hit = true;
  w.link_hit = {false, true, false};
  w.overlap_steps = 7;

  const Scene s = run.build(&w);
  const Capsule* wall = find_capsule(s, Layer::Walls, seg.from, seg.to);
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(same(wall->color, palette::wall_hit));
  const auto walls = std::count_if(s.boxes.begin(), s.boxes.end(), [&](const Box& b) {
    return b.layer == Layer::Walls && near(b.c, blk.position) && near(b.half, Vec2(0.1, 1.0)) &&
           same(b.color, palette::wall);
  });
  EXPECT_EQ(walls, 1);

  int fill = 0, outline = 0;
  for (const Box& b : s.boxes) {
    if (b.layer != Layer::Props) continue;
    EXPECT_TRUE(near(b.c, p.position));
    EXPECT_TRUE(near(b.half, 0.5 * p.size));
    EXPECT_NEAR(b.angle, 0.3, 1e-7);
    fill += b.stroke == 0 && same(b.color, palette::prop);
    outline += b.stroke > 0 && same(b.color, palette::prop_touch);
  }
  EXPECT_EQ(fill, 1);
  EXPECT_EQ(outline, 1);

  // The overlapping chassis and link 1 turn red; the others keep the mode colour.
  const Kinematics& k = run.sim.kinematics();
  EXPECT_TRUE(same(find_capsule(s, Layer::Robot, k.points[1], k.points[2])->color, palette::alarm));
  EXPECT_TRUE(same(find_capsule(s, Layer::Robot, k.points[0], k.points[1])->color, mode_color(run.sim.mode().mode)));
  const bool chassis_red = std::any_of(s.boxes.begin(), s.boxes.end(), [&](const Box& b) {
    return b.layer == Layer::Platform && b.stroke > 0 && same(b.color, palette::alarm);
  });
  EXPECT_TRUE(chassis_red);
  const Label* overlap = find_label(s, "overlap: now");
  ASSERT_NE(overlap, nullptr);
  EXPECT_TRUE(same(overlap->color, palette::alarm));
}

TEST(Overlay, ShowsTheStateInAsciiAndRedPastThresholds) {
  // Without the font file (scene/notation.hpp).
  set_notation(Notation::Ascii);
  SimRun run(load_scenario_arg(""));
  run.until(0.3);
  Scene s = run.build();
  ASSERT_NE(find_label(s, "t = 0.300 s"), nullptr);
  ASSERT_NE(find_label(s, "mode: e"), nullptr);
  const Label* jp = find_label(s, "||J+|| = ");
  ASSERT_NE(jp, nullptr);
  EXPECT_NE(jp->text.find("(rho' 4, rho 5)"), std::string::npos) << jp->text;
  EXPECT_TRUE(same(jp->color, palette::ink));
  const Label* d = find_label(s, "d(q,F^c) = ");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->text.find("(eps_e' 0.15, eps_e 0.05)"), std::string::npos) << d->text;
  ASSERT_NE(find_label(s, "align = "), nullptr);
  for (const Label& l : s.labels) {
    EXPECT_TRUE(l.screen);
    for (char c : l.text) EXPECT_TRUE(static_cast<unsigned char>(c) < 128 && c >= 32) << l.text;
  }
  // The overlay panel sits behind the text at the top-left.
  const bool panel = std::any_of(s.screen_rects.begin(), s.screen_rects.end(), [&](const ScreenRect& r) {
    return r.min.x <= jp->at.x && r.min.y <= jp->at.y && r.max.x > jp->at.x + 100 && r.color.a < 1.0f;
  });
  EXPECT_TRUE(panel);

  // Past rho' (in m, ||J^+|| rises on toward rho) the value turns red.
  while (run.sim.kinematics().jpinv() < run.sim.robot_spec().controller.rho_switch && run.sim.time() < 5.0) {
    run.steps(1);
  }
  ASSERT_GE(run.sim.kinematics().jpinv(), 4.0);
  s = run.build();
  EXPECT_TRUE(same(find_label(s, "||J+|| = ")->color, palette::alarm));
}

TEST(Notation, SuperscriptsTheTablesCaretsAndFallsBackToItsLabels) {
  EXPECT_EQ(superscripted("ε^e'"), "εᵉ'");
  EXPECT_EQ(superscripted("δ^m'"), "δᵐ'");
  EXPECT_EQ(superscripted("δ^p"), "δᵖ");
  EXPECT_EQ(superscripted("d(q, F^c)"), "d(q, Fᶜ)");
  EXPECT_EQ(superscripted("Δτᵗ"), "Δτᵗ");
  EXPECT_EQ(superscripted("x^2"), "x^2");
  set_notation(Notation::Unicode);
  EXPECT_EQ(key_symbol("eps_e_switch"), "εᵉ'");
  EXPECT_EQ(key_symbol("eps_m_switch"), "εᵐ'");
  EXPECT_EQ(key_symbol("rho_switch"), "ρ'");
  EXPECT_STREQ(sym(Sym::Jpinv), "‖J⁺‖");
  set_notation(Notation::Ascii);
  EXPECT_EQ(key_symbol("eps_e_switch"), "eps_e'");
  EXPECT_EQ(key_symbol("rho_switch"), "rho'");
  EXPECT_STREQ(sym(Sym::Jpinv), "||J+||");
}

TEST(Overlay, WritesThePapersSymbolsWithTheFont) {
  set_notation(Notation::Unicode);
  SimRun run(load_scenario_arg(""));
  run.until(0.3);
  const Scene s = run.build();
  const Label* jp = find_label(s, "‖J⁺‖ = ");
  ASSERT_NE(jp, nullptr);
  EXPECT_NE(jp->text.find("(ρ' 4, ρ 5)"), std::string::npos) << jp->text;
  const Label* d = find_label(s, "d(q, Fᶜ) = ");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->text.find("(εᵉ' 0.15, εᵉ 0.05)"), std::string::npos) << d->text;
  const Label* al = find_label(s, "align = ");
  ASSERT_NE(al, nullptr);
  EXPECT_NE(al->text.find("(εᵐ' 0.15, δᵖ 0.4)"), std::string::npos) << al->text;
  // The box behind the text is sized by characters, not bytes: as wide
  // as the ASCII overlay's, whose longest line has as many characters.
  const auto box_width = [](const Scene& sc) {
    float w = 0;
    for (const ScreenRect& r : sc.screen_rects) {
      if (r.min.y < 20.0f) w = std::max(w, r.max.x - r.min.x);
    }
    return w;
  };
  const float unicode_w = box_width(s);
  set_notation(Notation::Ascii);
  const float ascii_w = box_width(run.build());
  // "d(q, Fᶜ) = 1.11  (εᵉ' 0.15, εᵉ 0.05)" has 36 characters (66 bytes);
  // "d(q,F^c) = 1.11  (eps_e' 0.15, eps_e 0.05)" has 42.
  EXPECT_LT(unicode_w, ascii_w);
  EXPECT_GT(unicode_w, text_width_px(36, kOverlayText));
}

// At 640x360 the overlay is half the frame's width: the camera keeps the
// platform right of it (scene/camera_fit.hpp, overlay_band), in the Unicode
// notation and in ASCII (the wider overlay).
TEST(Overlay, ASmallFrameKeepsThePlatformClearOfTheOverlay) {
  for (const Notation n : {Notation::Unicode, Notation::Ascii}) {
    set_notation(n);
    for (const char* name : {"paper_3r", "path_circle"}) {
      SimRun run(load_scenario_arg(name));
      const Camera cam = fit_camera(run.sim, 640, 360);
      Scene s;
      build_scene(run.sim, run.hist, nullptr, cam, {}, s);
      // The overlay's and the legend's boxes: the screen rects at the left.
      float right = 0;
      for (const ScreenRect& r : s.screen_rects) {
        if (r.min.x <= kOverlayMargin) right = std::max(right, r.max.x);
      }
      ASSERT_GT(right, 200.0f) << name;
      const BodySpec& b = run.sim.robot_spec().body;
      const double body_px = 0.5 * std::hypot(b.chassis_length, b.chassis_width) * cam.pixels_per_meter;
      const Vec2 platform = cam.to_pixels(run.sim.kinematics().p_m);
      EXPECT_GT(platform.x() - body_px, right) << name << (n == Notation::Ascii ? " (ASCII)" : "");
    }
  }
}

// A frame less than 480 px tall gets the compact overlay and no legend, so
// that the wide pr_arm scene (whose camera cannot keep the band free) keeps
// its platform clear of the text.
TEST(Overlay, ASmallFrameGetsTheCompactOverlay) {
  set_notation(Notation::Unicode);
  SimRun run(load_scenario_arg("pr_arm"));
  const Camera cam = fit_camera(run.sim, 640, 360);
  Scene s;
  build_scene(run.sim, run.hist, nullptr, cam, {}, s);
  EXPECT_NE(find_label(s, "t = 0.000 s  mode: e"), nullptr);
  EXPECT_EQ(find_label(s, "error = "), nullptr);
  EXPECT_EQ(find_label(s, "end-effector task"), nullptr) << "the legend is left out";
  const BodySpec& b = run.sim.robot_spec().body;
  const Vec2 c = cam.to_pixels(run.sim.kinematics().p_m);
  // Half the chassis and wheels' extent (pr_arm starts heading along x).
  const double r = 0.5 * std::max(b.chassis_length, b.chassis_width + 2 * b.wheel_width) * cam.pixels_per_meter;
  for (const ScreenRect& rect : s.screen_rects) {
    if (rect.min.x > kOverlayMargin) continue;  // the scale bar and other boxes are elsewhere
    const bool apart = c.x() - r > rect.max.x || c.y() - r > rect.max.y || c.y() + r < rect.min.y;
    EXPECT_TRUE(apart) << "box " << rect.min.x << "," << rect.min.y << " .. " << rect.max.x << "," << rect.max.y
                       << " covers the platform at " << c.transpose() << " (radius " << r << " px)";
  }
}

TEST(Overlay, LegendListsTheFourModesAndMarksTheCurrentOne) {
  SimRun run(load_scenario_arg(""));
  const Scene s = run.build();
  ASSERT_EQ(run.sim.mode().mode, Mode::E);
  for (const char* m : {"e  ", "m  ", "p  ", "t  "}) {
    const Label* l = find_label(s, m);
    ASSERT_NE(l, nullptr) << m;
    EXPECT_TRUE(same(l->color, m[0] == 'e' ? palette::ink : palette::ink_muted)) << m;
  }
  EXPECT_NE(find_label(s, ">"), nullptr);
  for (const ModeInfo& mi : kModeTable) {
    const Color& c = mode_color(mi.mode);
    EXPECT_TRUE(std::any_of(s.screen_rects.begin(), s.screen_rects.end(), [&](const ScreenRect& r) {
      return same(r.color, c);
    })) << mi.letter;
  }
}

TEST(Allocation, SecondBuildReusesEveryBuffer) {
  SimRun run(load_scenario_arg(""));
  run.until(3.5);  // ghosts, a trail, and the sim in some mode
  WorldSnapshot w;
  w.props.push_back(PropPose{});
  w.walls.push_back(WallSpec{});
  w.wall_hit = {true};
  const Camera cam = fit_camera(run.sim, 1280, 720);
  Scene s;
  build_scene(run.sim, run.hist, &w, cam, {}, s);
  const auto caps = [&] {
    return std::vector<std::size_t>{s.discs.capacity(),       s.capsules.capacity(), s.boxes.capacity(),
                                    s.arcs.capacity(),        s.ellipses.capacity(), s.labels.capacity(),
                                    s.screen_rects.capacity()};
  };
  const auto before = caps();
  const std::size_t items = s.capsules.size() + s.discs.size() + s.labels.size();
  g_allocations = 0;
  g_counting = true;
  build_scene(run.sim, run.hist, &w, cam, {}, s);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(caps(), before);
  EXPECT_EQ(s.capsules.size() + s.discs.size() + s.labels.size(), items);
}

TEST(Allocation, RecordingTheHistoryNeverAllocates) {
  SimRun run(load_scenario_arg(""));
  g_allocations = 0;
  g_counting = true;
  run.until(5.0);  // steps and records; Simulation::step() itself allocates nothing
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(run.hist.ghosts().size(), 3u);
}

}  // namespace
}  // namespace mm::scene

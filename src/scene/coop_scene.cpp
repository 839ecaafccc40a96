#include "scene/coop_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "scene/camera_fit.hpp"
#include "scene/grid.hpp"
#include "scene/label_writer.hpp"
#include "scene/markers.hpp"
#include "scene/overlay.hpp"
#include "scene/palette.hpp"
#include "scene/robot_shapes.hpp"

namespace mm::scene {

namespace {

// Opaque: a polygon is filled by overlapping strokes, whose overlaps would
// show as streaks if they were translucent.
const Color kObjectFill = srgb(0x8B5A2B);
const Color kObjectEdge = srgb(0x5A3A1B);
const Color kObjectRef = srgb(0xD62728, 0.55f);
constexpr float kEdgeWidth = 0.025f;     // polygon outline [m]
constexpr float kRefPx = 1.5f;           // reference outline [px]
constexpr double kPanelFrameGap = 0.08;  // the panel robot's frame, beyond the chassis [m]
constexpr float kPanelFramePx = 2.0f;    // its line [px]

P2 p2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

// The object's outline (box corners or polygon vertices) in the world.
int outline(const ObjectSpec& spec, const Pose2& pose, Vec2* out) {
  if (spec.shape == ObjectShape::Box) {
    const double hx = 0.5 * spec.size.x(), hy = 0.5 * spec.size.y();
    const Vec2 corners[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    for (int i = 0; i < 4; ++i) out[i] = object_point(pose, corners[i]);
    return 4;
  }
  const int n = static_cast<int>(spec.vertices.size());
  for (int i = 0; i < n; ++i) out[i] = object_point(pose, spec.vertices[static_cast<std::size_t>(i)]);
  return n;
}

void add_outline(const Vec2* v, int n, float width, float pixel_width, const Color& c, Layer layer, Scene& out) {
  for (int i = 0; i < n; ++i) {
    Capsule cap;
    cap.a = p2(v[i]);
    cap.b = p2(v[(i + 1) % n]);
    cap.width = width;
    cap.pixel_width = pixel_width;
    cap.color = c;
    cap.layer = layer;
    out.capsules.push_back(cap);
  }
}

// A box is one filled Box; a polygon is filled by a fan of capsules from
// its first vertex (the scene has no polygon primitive), then outlined.
void add_object(const ObjectSpec& spec, const Pose2& pose, Scene& out) {
  Vec2 v[8];
  const int n = outline(spec, pose, v);
  if (spec.shape == ObjectShape::Box) {
    Box b;
    b.c = p2(pose.p);
    b.half = {static_cast<float>(0.5 * spec.size.x()), static_cast<float>(0.5 * spec.size.y())};
    b.angle = static_cast<float>(pose.phi);
    b.color = kObjectFill;
    b.layer = Layer::Props;
    out.boxes.push_back(b);
  } else {
    constexpr int kStrokes = 24;  // per triangle of the fan
    for (int t = 1; t + 1 < n; ++t) {
      const double width = std::max((v[t] - v[t + 1]).norm() / kStrokes * 1.6, 0.01);
      for (int k = 0; k <= kStrokes; ++k) {
        const Vec2 far = v[t] + (v[t + 1] - v[t]) * (static_cast<double>(k) / kStrokes);
        // Shortened by the cap radius so the round end stays inside.
        const Vec2 d = far - v[0];
        const double len = d.norm();
        if (len < width) continue;
        Capsule cap;
        cap.a = p2(v[0] + d * (0.5 * width / len));
        cap.b = p2(far - d * (0.5 * width / len));
        cap.width = static_cast<float>(width);
        cap.color = kObjectFill;
        cap.layer = Layer::Props;
        out.capsules.push_back(cap);
      }
    }
  }
  add_outline(v, n, kEdgeWidth, 0.0f, kObjectEdge, Layer::Props, out);
}

// The object path as the reference positions joined by 2 px lines, a dot
// at each vertex, and the reference outline at the end pose.
void add_object_path(const RunSpec& sc, Scene& out) {
  const std::vector<Pose2>& poses = sc.transport->object_path.poses;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    Capsule cap;
    cap.a = p2(poses[i].p);
    cap.b = p2(poses[i + 1].p);
    cap.pixel_width = 2.0f;
    cap.color = palette::path;
    cap.layer = Layer::Path;
    out.capsules.push_back(cap);
  }
  for (const Pose2& p : poses) out.discs.push_back({p2(p.p), 0.03f, 0.0f, palette::path, Layer::Path});
  Vec2 v[8];
  const int n = outline(sc.transport->object, poses.back(), v);
  add_outline(v, n, 0.0f, kRefPx, palette::path, Layer::Path, out);
}

void add_coop_overlay(const Run& sim, const Camera& cam, Scene& out, LabelWriter& labels) {
  constexpr int kMaxLines = 2 + kMaxCoopRobots;
  char text[kMaxLines][96];
  const Color* colors[kMaxLines];
  int n = 0;
  std::snprintf(text[n], 96, "t = %.3f s", sim.time());
  colors[n++] = &palette::ink;
  const double length = sim.spec().transport->object_path.total_length();
  std::snprintf(text[n], 96, "object path s = %.3f / %.3f m%s", std::min(sim.path_s(), length), length,
                sim.path_finished()     ? " (end)"
                : sim.path_rate() > 0.0 ? ""
                                        : " (held)");
  colors[n++] = &palette::ink;
  for (int i = 0; i < sim.num_robots(); ++i) {
    const ModeState& m = sim.robot(i).mode();
    if (m.mode == Mode::T) {
      std::snprintf(text[n], 96, "robot %d: t (%c -> %c)  error %.4f m", i, mode_char(m.from), mode_char(m.to),
                    sim.robot(i).tracking_error());
    } else {
      std::snprintf(text[n], 96, "robot %d: %c  error %.4f m", i, mode_char(m.mode), sim.robot(i).tracking_error());
    }
    colors[n++] = &mode_color(m.mode);
  }
  const float line = std::round(kOverlayText * 1.35f);
  const float pad = 8.0f;
  std::size_t widest = 0;
  for (int i = 0; i < n; ++i) widest = std::max(widest, std::strlen(text[i]));
  const float x0 = kOverlayMargin, y0 = kOverlayMargin;
  const float bottom = y0 + 2.0f * pad + n * line;
  out.screen_rects.push_back(
      {{x0, y0}, {x0 + 2.0f * pad + text_width_px(widest, kOverlayText), bottom}, palette::panel});
  for (int i = 0; i < n; ++i) labels.add(text[i], {x0 + pad, y0 + pad + i * line}, true, kOverlayText, *colors[i]);
  // Each robot has its own mode; a frame under kCompactOverlayHeight has no
  // room for the legend, as a single robot's (scene_builder.cpp).
  if (cam.height >= kCompactOverlayHeight) add_legend(std::nullopt, bottom, out, labels);
}

}  // namespace

void build_coop_scene(const Run& sim, const std::vector<History>& histories, const Pose2* object, const Camera& cam,
                      Scene& out, int panel_robot) {
  out.clear_shapes();  // labels are not cleared: LabelWriter reuses their strings
  LabelWriter labels(out);
  const RunSpec& sc = sim.spec();

  add_grid(cam, 40.0, out);
  add_object_path(sc, out);
  add_object(sc.transport->object, object ? *object : sim.fitted_pose(), out);
  for (int i = 0; i < sim.num_robots(); ++i) {
    const Simulation& r = sim.robot(i);
    const RobotSpec& rs = r.robot_spec();
    if (static_cast<std::size_t>(i) < histories.size()) {
      const History& h = histories[static_cast<std::size_t>(i)];
      add_trail(h.trail(), r.kinematics().p_e, r.time(), h.options().trail_seconds, out);
    }
    add_robot(rs.robot, rs.body, r.kinematics(), mode_color(r.mode().mode), RobotHits{}, out);
    add_joints(rs.robot, rs.body, r.kinematics(), r.state().q, rs.controller.eps_e_switch, true, RobotHits{}, out);
    add_target(r.reference().p, out);
    // The robot the panel's editors act on is framed, so that an edit is
    // seen to go to it: a rectangle round its platform, clear of the wheels.
    if (i == panel_robot) {
      const BodySpec& b = rs.body;
      const double hx = 0.5 * std::max(b.chassis_length, 2.0 * b.wheel_radius) + kPanelFrameGap;
      const double hy = 0.5 * (b.chassis_width + b.wheel_width) + kPanelFrameGap;
      const Pose2 platform{r.kinematics().p_m, r.state().theta};  // the chassis frame
      const Vec2 corners[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      Vec2 v[4];
      for (int c = 0; c < 4; ++c) v[c] = object_point(platform, corners[c]);
      add_outline(v, 4, 0.0f, kPanelFramePx, palette::ink, Layer::Markers, out);
    }
    // Each robot named beside its platform, in its mode's colour, as the
    // overlay, the panel and the trace (rI.) number it.
    char name[32];  // "robot ", any int and " (panel)"
    std::snprintf(name, sizeof name, "robot %d%s", i, i == panel_robot ? " (panel)" : "");
    const Vec2 at = r.kinematics().p_m + Vec2(-0.25, -0.5 * rs.body.chassis_width - 0.18);
    labels.add(name, {static_cast<float>(at.x()), static_cast<float>(at.y())}, false, kOverlayText,
               mode_color(r.mode().mode));
  }
  add_coop_overlay(sim, cam, out, labels);
  add_scale_bar(cam, out, labels);
  labels.finish();
}

Camera fit_coop_camera(const Run& sim, int width, int height, Vec2* focus_px) {
  const RunSpec& sc = sim.spec();
  const Pose2& start = sc.transport->object_path.poses.front();
  Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
  // Every robot point at t = 0 carried rigidly with the object to each pose
  // of its path: where the robots will be, roughly, as they carry it.
  const auto add = [&](const Vec2& x0, double r) {
    for (const Pose2& p : sc.transport->object_path.poses) {
      const Pose2 moved{p.p, p.phi - start.phi};
      const Vec2 x = object_point(moved, x0 - start.p);
      lo = lo.cwiseMin(x - Vec2::Constant(r));
      hi = hi.cwiseMax(x + Vec2::Constant(r));
    }
  };
  for (int i = 0; i < sim.num_robots(); ++i) {
    const Simulation& r = sim.robot(i);
    const BodySpec& b = r.robot_spec().body;
    add(r.kinematics().p_m,
        std::hypot(std::max(0.5 * b.chassis_length, b.wheel_radius), 0.5 * b.chassis_width + 0.5 * b.wheel_width));
    for (int j = 0; j <= r.robot_spec().robot.n; ++j) add(r.kinematics().points[j], 0.5 * b.link_width);
  }
  // The overlay: t, the object's path, a line per robot; the legend unless compact.
  return fit_camera_box(lo, hi, width, height, overlay_block_px(2 + sim.num_robots(), height >= kCompactOverlayHeight),
                        focus_px);
}

}  // namespace mm::scene

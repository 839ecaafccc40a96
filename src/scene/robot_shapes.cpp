#include "scene/robot_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/palette.hpp"
#include "scene/shapes.hpp"

namespace mm::scene {

namespace {

double angle_of(const Vec2& d) { return std::atan2(d.y(), d.x()); }

// World direction of the link joint i sits on (the heading for the root).
const Vec2& prev_dir(const Robot& robot, const Kinematics& k, int i) {
  return robot.parent[i] < 0 ? k.heading : k.link_dir[robot.parent[i]];
}

// Wheel centres [m]: on the axle at +-width/2 from p_m.
Vec2 wheel_center(const BodySpec& b, const Kinematics& k, double side) {
  return k.p_m + side * 0.5 * b.chassis_width * k.lateral;
}

void add_arrow(const Vec2& from, const Vec2& to, double width, const Color& c, Layer l, Scene& out) {
  const Vec2 back = -0.35 * (to - from);  // a barb is 35 % of the shaft
  out.capsules.push_back(capsule(from, to, width, c, l));
  // Barbs at +-30 degrees off the shaft.
  const double c30 = std::cos(std::numbers::pi / 6), s30 = std::sin(std::numbers::pi / 6);
  for (double s : {1.0, -1.0}) {
    const Vec2 barb(c30 * back.x() - s * s30 * back.y(), s * s30 * back.x() + c30 * back.y());
    out.capsules.push_back(capsule(to, to + barb, width, c, l));
  }
}

}  // namespace

double limit_arc_radius(const BodySpec& body) { return std::max(0.1, 2.5 * body.link_width); }

void add_robot(const Robot& robot, const BodySpec& body, const Kinematics& k, const Color& link_color,
               const RobotHits& hits, Scene& out) {
  const double theta = angle_of(k.heading);
  const Vec2 half(0.5 * body.chassis_length, 0.5 * body.chassis_width);
  const Color fill = hits.chassis ? with_alpha(palette::alarm, 0.55f) : palette::chassis;
  const Color edge = hits.chassis ? palette::alarm : palette::chassis_edge;
  out.boxes.push_back(box(k.p_m, half, theta, fill, Layer::Platform));
  out.boxes.push_back(box(k.p_m, half, theta, edge, Layer::Platform, 0.012));
  const Vec2 wheel_half(body.wheel_radius, 0.5 * body.wheel_width);
  for (double side : {1.0, -1.0}) {
    out.boxes.push_back(box(wheel_center(body, k, side), wheel_half, theta, palette::wheel, Layer::Platform));
  }
  // Heading: an arrow along R e1 over the chassis, 60 % of its length.
  add_arrow(k.p_m - 0.25 * body.chassis_length * k.heading, k.p_m + 0.35 * body.chassis_length * k.heading, 0.02,
            palette::heading, Layer::Robot, out);

  for (int i = 0; i < robot.n; ++i) {
    const Color& c = hits.link(i) ? palette::alarm : link_color;
    out.capsules.push_back(capsule(k.points[i], k.link_end[i], body.link_width, c, Layer::Robot));
  }
}

void add_joints(const Robot& robot, const BodySpec& body, const Kinematics& k, const VecQ& q, double warn, bool ranges,
                const RobotHits& hits, Scene& out) {
  const double lw = body.link_width;
  const double r = limit_arc_radius(body);
  const double thin = 0.25 * lw;  // range strokes [m]
  for (int i = 0; i < robot.n; ++i) {
    const Joint& j = robot.joints[i];
    const Vec2& c = k.points[i];
    const bool near = (j.has_min() && q[i] - j.min <= warn) || (j.has_max() && j.max - q[i] <= warn);
    const Color range = near ? with_alpha(palette::alarm, 0.8f) : palette::limit_arc;
    if (ranges && j.type == JointType::Revolute && (j.has_min() || j.has_max())) {
      const double prev = angle_of(prev_dir(robot, k, i));
      if (j.has_min() && j.has_max()) {
        Arc a;
        a.c = p2(c);
        a.r = static_cast<float>(r);
        a.a0 = static_cast<float>(prev + j.min);
        a.a1 = static_cast<float>(prev + j.max);
        a.width = static_cast<float>(thin);
        a.color = range;
        a.layer = Layer::Joints;
        out.arcs.push_back(a);
      }
      for (double lim : {j.min, j.max}) {
        if (!std::isfinite(lim)) continue;
        const Vec2 d = unit(prev + lim);
        out.capsules.push_back(capsule(c + 0.75 * r * d, c + 1.2 * r * d, thin, range, Layer::Joints));
      }
      // Needle at the current angle prev + q_i, which is link i's direction.
      out.capsules.push_back(capsule(c, c + 1.2 * r * k.link_dir[i], thin, palette::needle, Layer::Joints));
    }
    if (ranges && j.type == JointType::Prismatic && j.has_min() && j.has_max()) {
      const Vec2& d = k.link_dir[i];
      const Vec2 a = c + (j.length + j.min) * d, b = c + (j.length + j.max) * d;
      out.capsules.push_back(capsule(a, b, thin, range, Layer::Joints));
      const Vec2 across = 0.9 * lw * perp(d);
      for (const Vec2& e : {a, b}) out.capsules.push_back(capsule(e - across, e + across, thin, range, Layer::Joints));
    }
    out.discs.push_back(disc(c, 0.5 * lw, palette::ink, Layer::Joints));
    out.discs.push_back(disc(c, 0.2 * lw, palette::heading, Layer::Joints));
  }
  const Color& ee_color = hits.ee ? palette::alarm : palette::ink;
  if (robot.tree.active) {
    // A tree: a hand on every tip, and a hairline from each tip of the
    // operational point to p_e, which gets the EE disc with a light centre.
    for (int i = 0; i < robot.n; ++i) {
      if (!robot.is_tip(i)) continue;
      out.discs.push_back(disc(k.link_end[i], 0.65 * lw, ee_color, Layer::Joints));
      if (!robot.is_op_tip(i)) continue;
      out.capsules.push_back(hairline(k.link_end[i], k.p_e, 1.5f, palette::ink_muted, Layer::Joints));
    }
    out.discs.push_back(disc(k.p_e, 0.55 * lw, palette::ink, Layer::Joints));
    out.discs.push_back(disc(k.p_e, 0.3 * lw, palette::heading, Layer::Joints));
    return;
  }
  out.discs.push_back(disc(k.p_e, 0.65 * lw, ee_color, Layer::Joints));
}

void add_ghost(const Robot& robot, const BodySpec& body, const Kinematics& k, Scene& out) {
  const double theta = angle_of(k.heading);
  const double edge = 0.012;  // outline width [m]
  out.boxes.push_back(box(k.p_m, Vec2(0.5 * body.chassis_length, 0.5 * body.chassis_width), theta, palette::ghost,
                          Layer::Ghosts, edge));
  for (double side : {1.0, -1.0}) {
    out.boxes.push_back(box(wheel_center(body, k, side), Vec2(body.wheel_radius, 0.5 * body.wheel_width), theta,
                            palette::ghost, Layer::Ghosts, edge));
  }
  for (int i = 0; i < robot.n; ++i) {
    out.capsules.push_back(capsule(k.points[i], k.link_end[i], body.link_width, palette::ghost, Layer::Ghosts));
  }
}

}  // namespace mm::scene

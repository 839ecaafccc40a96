#include "core/io/scenario_writer.hpp"

#include <charconv>
#include <sstream>
#include <string_view>

#include "core/spec/param_table.hpp"
#include "core/util/number_text.hpp"

namespace mm {

namespace {

// Shortest text that reads back as the same double, and as a float.
std::string num(double v) { return number_text(v, NumberStyle::TomlFloat); }

// Built with append: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
std::string vec(const Vec2& v) {
  std::string s = "[";
  s.append(num(v.x())).append(", ").append(num(v.y())).append("]");
  return s;
}

// "[a, b, c]" from the items' texts.
template <typename Item>
std::string list(int count, Item item) {
  std::string s = "[";
  for (int i = 0; i < count; ++i) s.append(i ? ", " : "").append(item(i));
  return s.append("]");
}

class Writer {
 public:
  void table(const char* name) { out_ << "\n[" << prefix_ << name << "]\n"; }
  void array_table(const char* name) { out_ << "\n[[" << prefix_ << name << "]]\n"; }
  // Tables under a robot of a cooperative file: "robots." ([robots.platform]).
  void set_prefix(std::string prefix) { prefix_ = std::move(prefix); }
  void key(const char* k, double v) { out_ << k << " = " << num(v) << "\n"; }
  void key(const char* k, bool v) { out_ << k << " = " << (v ? "true" : "false") << "\n"; }
  void key(const char* k, const std::string& text) { out_ << k << " = " << quoted(text) << "\n"; }
  void key(const char* k, const Vec2& v) { out_ << k << " = " << vec(v) << "\n"; }
  void raw(const char* k, const std::string& value) { out_ << k << " = " << value << "\n"; }
  std::string str() const { return out_.str(); }

  static std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }

 private:
  std::ostringstream out_;
  std::string prefix_;
};

void write_joints(Writer& w, const RobotSpec& s) {
  for (int i = 0; i < s.robot.n; ++i) {
    const Joint& j = s.robot.joints[i];
    w.array_table("joints");
    // Only where it differs from the default (the joint before), so that
    // chains are written as before.
    if (i > 0 && s.robot.parent[i] != i - 1) w.raw("parent", std::to_string(s.robot.parent[i] + 1));
    w.key("type", std::string(j.type == JointType::Revolute ? "revolute" : "prismatic"));
    w.key("length", j.length);
    if (j.has_min()) w.key("min", j.min);
    if (j.has_max()) w.key("max", j.max);
    w.key("q0", s.initial.q[i]);
    w.key("q_star", s.controller.q_star[i]);
    w.key("u_q_max", s.controller.u_q_max[i]);
  }
  if (s.robot.ee_tips != 0) {
    w.table("ee");
    std::string tips;
    for (int i = 0; i < s.robot.n; ++i) {
      if ((s.robot.ee_tips >> i) & 1u) tips.append(tips.empty() ? "" : ", ").append(std::to_string(i + 1));
    }
    w.raw("tips", "[" + tips + "]");
  }
  if (s.robot.num_constraints() > 0) {
    w.table("constraints");
    const int rows = s.robot.num_constraints();
    w.raw("A", list(rows, [&](int k) { return list(s.robot.n, [&](int i) { return num(s.robot.A(k, i)); }); }));
    w.raw("b", list(rows, [&](int k) { return num(s.robot.b[k]); }));
  }
}

void write_reference(Writer& w, const Path& p) {
  if (p.kind == PathKind::SetPoint) {
    w.table("target");
    w.key("x", p.target.x());
    w.key("y", p.target.y());
    return;
  }
  w.table("path");
  if (p.kind == PathKind::Circle) {
    w.key("type", std::string("circle"));
    w.key("center", p.center);
    w.key("radius", p.radius);
    w.key("start_angle", p.start_angle);
    if (p.laps > 0.0) w.key("laps", p.laps);
  } else if (p.kind == PathKind::Lemniscate) {
    w.key("type", std::string("lemniscate"));
    w.key("center", p.center);
    w.key("size", p.size);
    w.key("angle", p.angle);
    if (p.laps > 0.0) w.key("laps", p.laps);
  } else {
    w.key("type", std::string("polyline"));
    w.raw("points", list(static_cast<int>(p.points.size()), [&](int i) { return vec(p.points[i]); }));
    w.key("loop", p.loop);
  }
  w.key("speed", p.speed);
}

// [controller] or [sim], from the parameter table. u_q_max is written per
// joint with [[joints]] (write_joints), which the reader lets win.
void write_section(Writer& w, std::string_view section, const ControllerParams& c, const SimParams& sim) {
  w.table(std::string(section).c_str());
  for (const ParamInfo& k : param_table()) {
    if (k.section != section) continue;
    const std::string name(k.name);
    if (k.type == ParamType::Number) w.key(name.c_str(), k.value(c, sim));
    if (k.type == ParamType::Flag) w.key(name.c_str(), c.*k.controller_flag);
  }
}

void write_world(Writer& w, const WorldSpec& world) {
  for (const PropSpec& p : world.props) {
    w.array_table("props");
    if (!p.name.empty()) w.key("name", p.name);
    if (p.shape == PropShape::Box) {
      w.key("shape", std::string("box"));
      w.key("size", p.size);
    } else {
      w.key("shape", std::string("disc"));
      w.key("radius", p.radius);
    }
    w.key("x", p.position.x());
    w.key("y", p.position.y());
    w.key("angle", p.angle);
    w.key("density", p.density);
    w.key("friction", p.friction);
    w.key("damping", p.damping);
  }
  for (const WallSpec& wall : world.walls) {
    w.array_table("walls");
    if (wall.shape == WallShape::Segment) {
      w.key("shape", std::string("segment"));
      w.key("from", wall.from);
      w.key("to", wall.to);
    } else {
      w.key("shape", std::string("box"));
      w.key("x", wall.position.x());
      w.key("y", wall.position.y());
      w.key("size", wall.size);
      w.key("angle", wall.angle);
    }
  }
  if (world.push.enabled) {
    const PushSpec& p = world.push;
    w.table("push");
    w.key("prop", world.props.at(static_cast<std::size_t>(p.prop)).name);
    w.key("goal", p.goal);
    w.key("tolerance", p.tolerance);
    w.key("press", p.press);
    w.key("target_speed", p.target_speed);
  }
}

// A robot's own keys: [platform], [[joints]], [ee], [constraints].
void write_robot(Writer& w, const RobotSpec& s) {
  w.table("platform");
  w.key("x", s.initial.x);
  w.key("y", s.initial.y);
  w.key("theta", s.initial.theta);
  w.key("joint_offset", s.robot.joint_offset);
  w.key("length", s.body.chassis_length);
  w.key("width", s.body.chassis_width);
  w.key("wheel_radius", s.body.wheel_radius);
  w.key("wheel_width", s.body.wheel_width);
  w.key("link_width", s.body.link_width);
  write_joints(w, s);
}

}  // namespace

std::string scenario_to_toml(const Scenario& s) {
  Writer w;
  w.key("name", s.name);
  write_robot(w, s);
  write_reference(w, s.path);
  write_section(w, "controller", s.controller, s.sim);
  write_section(w, "sim", s.controller, s.sim);
  write_world(w, s.world);
  return "# Written by mmsim: the scenario with the parameters in force when saved.\n" + w.str();
}

std::string run_to_toml(const RunSpec& spec) {
  if (!spec.transport) return scenario_to_toml(single_robot_scenario(spec));
  const TransportSpec& t = *spec.transport;
  Writer w;
  w.key("name", spec.name);
  w.table("object");
  if (t.object.shape == ObjectShape::Box) {
    w.key("shape", std::string("box"));
    w.key("size", t.object.size);
  } else {
    w.key("shape", std::string("polygon"));
    w.raw("vertices",
          list(static_cast<int>(t.object.vertices.size()), [&](int i) { return vec(t.object.vertices[i]); }));
  }
  w.key("mass", t.object.mass);
  w.key("damping", t.object.damping);
  w.table("object_path");
  w.key("type", std::string("polyline"));
  w.raw("poses", list(static_cast<int>(t.object_path.poses.size()), [&](int i) {
          const Pose2& p = t.object_path.poses[static_cast<std::size_t>(i)];
          return "[" + num(p.p.x()) + ", " + num(p.p.y()) + ", " + num(p.phi) + "]";
        }));
  w.key("speed", t.object_path.speed);
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& r = spec.robots[i];
    w.set_prefix("");
    w.array_table("robots");
    w.key("grasp", t.grasps[i]);
    w.set_prefix("robots.");
    write_robot(w, r);
    write_section(w, "controller", r.controller, spec.sim);
  }
  w.set_prefix("");
  write_section(w, "sim", spec.robots.front().controller, spec.sim);
  return "# Written by mmsim: the scenario with the parameters in force when saved.\n" + w.str();
}

}  // namespace mm

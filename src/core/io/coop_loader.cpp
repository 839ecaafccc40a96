#include "core/io/coop_loader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "core/control/conditions.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/sim/run.hpp"
#include "core/io/coop_sections.hpp"
#include "core/model/kinematics.hpp"
#include "core/util/input_error.hpp"
#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"
#include "core/io/toml_overrides.hpp"
#include "core/io/toml_path.hpp"
#include "core/io/toml_reader.hpp"
#include "core/util/number_text.hpp"

namespace mm {

namespace {

using scenario_io::number_text;
using scenario_io::TableReader;

// Built by appending: GCC 12 warns falsely about "literal" + std::string.
std::string robot_key(std::size_t i) {
  std::string key = "robots.";
  return key.append(std::to_string(i));
}

// Positions and distances in messages, to 6 digits: 2.1, not 2.0999999999999996.
std::string short_text(double v) { return number_text(v, NumberStyle::Digits6); }

std::string vec_text(const Vec2& v) {
  std::string text(1, '(');
  return text.append(short_text(v.x())).append(", ").append(short_text(v.y())).append(1, ')');
}

[[noreturn]] void fail_near(const toml::table& doc, const std::string& source, const std::string& key,
                            const std::string& rule) {
  const toml::node* where = scenario_io::find_nearest(doc, key);
  throw InputError(key, scenario_io::node_location(where, source) + ": key '" + key + "': " + rule);
}

// The load-time conditions on one robot's parameters, named under its
// prefix: a failed error stops the load, a failed warning is kept in
// s.warnings for the front end.
// The key named is the --set the user gave, if it is one the rule reads
// (scenario_loader.hpp, reported_key): robots.I.KEY for this robot's keys,
// sim.* for the shared ones.
void check_robot_conditions(const toml::table& doc, Scenario& s, const std::string& prefix, const SimParams& sim,
                            const std::vector<Override>& overrides) {
  std::vector<Override> own;  // this robot's --set, without the prefix, and the shared sim.*
  for (const Override& o : overrides) {
    if (o.key.rfind(prefix, 0) == 0) own.push_back({o.key.substr(prefix.size()), o.value});
    if (o.key.rfind("sim.", 0) == 0) own.push_back(o);
  }
  for (const Condition& c : check_conditions(s.robot, s.controller, s.initial, sim.dt, sim.duration)) {
    if (c.ok) continue;
    const std::string named = reported_key(c, own);
    const std::string key = named.rfind("sim.", 0) == 0 ? named : prefix + named;
    std::string rule = c.rule + (c.detail.empty() ? "" : " (" + c.detail + ")");
    if (c.severity == Severity::Error) {
      const auto written = [&](const std::string& k) {
        return scenario_io::find_exact(doc, k.rfind("sim.", 0) == 0 ? k : prefix + k) != nullptr;
      };
      rule += ". " + condition_advice(c, suggest_fixes(condition_inputs(s, sim), c), written, prefix);
      fail_near(doc, s.source, key, rule);
    }
    s.warnings.push_back(scenario_io::node_location(scenario_io::find_nearest(doc, key), s.source) + ": key '" + key +
                         "': " + rule);
  }
}

// One [[robots]] entry: its scenario, and its grasp point into grasp.
Scenario read_robot(const toml::table& doc, const TableReader& root, std::size_t i, const RunSpec& c,
                    const std::vector<Override>& overrides, LoadFor load_for, Vec2& grasp) {
  const toml::array& robots = *root.optional_array("robots");
  const std::string prefix = robot_key(i);
  const toml::table* table = robots.get(i)->as_table();
  if (table == nullptr) scenario_io::fail_at(*robots.get(i), prefix, c.source, "expected a [[robots]] table");
  const TableReader r(*table, prefix, c.source);
  // A robot entry takes the robot keys of a single scenario and its grasp point.
  r.check_keys(scenario_io::section_keys("robots"), "a [[robots]] entry");
  Scenario s;
  s.source = c.source;
  s.name = c.name;
  s.name.append(", robot ").append(std::to_string(i));
  s.sim = c.sim;
  scenario_io::read_platform(r, s);
  const scenario_io::JointRateLimits rates = scenario_io::read_joints(r, s);
  // The object hangs on the EE's one body, the end of the last link: a tree's
  // operational point between hands has none, so a carrier is a chain.
  for (int j = 1; j < s.robot.n; ++j) {
    if (s.robot.parent[j] != j - 1) {
      r.fail_key(joint_key(j) + ".parent",
                 "a robot that carries the object is a serial chain (no parent keys): the grasp is at the end of its "
                 "last link");
    }
  }
  scenario_io::read_constraints(r, s);
  scenario_io::read_controller(r, rates, s);
  if (!r.has("grasp")) r.fail_key("grasp", "missing; required: the grasp point [x, y] in the object frame");
  grasp = scenario_io::to_vec2(*r.get("grasp"), r.key_path("grasp"), c.source);
  if (load_for != LoadFor::Check) check_robot_conditions(doc, s, prefix + ".", c.sim, overrides);
  return s;
}

// The fastest any grasp point moves along the path, per unit of ds/dt: on
// segment k, |dp/ds| <= h' (|dc| + |g| |dphi|) / l_k with h' <= 3/2.
double max_grasp_speed_factor(const PosePath& path, const Vec2& g) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < path.poses.size(); ++k) {
    const double dc = (path.poses[k + 1].p - path.poses[k].p).norm();
    const double dphi = std::abs(path.poses[k + 1].phi - path.poses[k].phi);
    worst = std::max(worst, kMaxEaseSlope * (dc + g.norm() * dphi) / path.segment_length(k));
  }
  return worst;
}

void check_path(const toml::table& doc, const RunSpec& c) {
  const PosePath& path = c.transport->object_path;
  for (std::size_t k = 0; k + 1 < path.poses.size(); ++k) {
    if (path.segment_length(k) < 1e-6) {
      fail_near(doc, c.source, "object_path.poses." + std::to_string(k + 1),
                "repeats the pose before it; consecutive poses must differ");
    }
  }
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const double v = path.speed * max_grasp_speed_factor(path, c.transport->grasps[i]);
    const double v_max = c.robots[i].controller.v_e_max;
    if (v >= v_max) {
      fail_near(doc, c.source, "object_path.speed",
                "= " + number_text(path.speed) + ": the grasp point of " + robot_key(i) + " would move at up to " +
                    short_text(v) + " m/s; must be < " + robot_key(i) + ".controller.v_e_max = " + number_text(v_max) +
                    " (the EE could not keep up)");
    }
  }
}

// At t = 0 each grasp point must be within the arm's reach of its first
// joint, and each EE on its grasp point.
void check_start(const toml::table& doc, const RunSpec& c) {
  const Pose2& start = c.transport->object_path.poses.front();
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const RobotSpec& s = c.robots[i];
    const std::string prefix = robot_key(i);
    Kinematics k;
    compute_kinematics(s.robot, s.initial, k);
    const Vec2 grasp = object_point(start, c.transport->grasps[i]);
    const double distance = (grasp - k.points[0]).norm();
    if (distance > s.robot.reach()) {
      fail_near(doc, c.source, prefix + ".grasp",
                "the grasp point is at " + vec_text(grasp) + " at t = 0, " + short_text(distance) +
                    " m from the robot's first joint at " + vec_text(k.points[0]) + ", beyond the arm's reach of " +
                    short_text(s.robot.reach()) + " m");
    }
    const double miss = (grasp - k.p_e).norm();
    if (miss > kGraspStartTolerance) {
      fail_near(doc, c.source, prefix + ".platform",
                "the EE starts at " + vec_text(k.p_e) + ", " + short_text(miss) + " m from its grasp point " +
                    vec_text(grasp) + "; it must start within " + short_text(kGraspStartTolerance) +
                    " m of it (move the platform or change q0)");
    }
  }
}

RunSpec build_coop(const toml::table& doc, const std::string& source, const std::vector<Override>& overrides,
                   LoadFor load_for) {
  const TableReader root(doc, "", source);
  root.check_keys(scenario_io::section_keys("coop.top"));
  RunSpec c;
  TransportSpec& t = c.transport.emplace();
  c.source = source;
  c.name = root.optional_string("name").value_or(std::filesystem::path(source).stem().string());
  Scenario shared;
  scenario_io::read_sim(root, shared);
  c.sim = shared.sim;
  const toml::array* robots = root.optional_array("robots");
  if (robots == nullptr) root.fail_key("robots", "missing; required: [[robots]] tables");
  if (robots->size() < 2 || robots->size() > static_cast<std::size_t>(kMaxCoopRobots)) {
    root.fail_value("robots", std::to_string(robots->size()).append(" robots given") +
                                  "; cooperative transport takes 2 to " + std::to_string(kMaxCoopRobots));
  }
  t.grasps.resize(robots->size());
  for (std::size_t i = 0; i < robots->size(); ++i) {
    Scenario robot = read_robot(doc, root, i, c, overrides, load_for, t.grasps[i]);
    c.warnings.insert(c.warnings.end(), robot.warnings.begin(), robot.warnings.end());
    c.robots.push_back(std::move(robot));
  }
  coop_io::read_object(root, t.object);
  coop_io::read_object_path(root, t.object_path);
  // A turn of the object moves the farthest grasp point by this much per radian.
  double radius = 0.05;
  for (const Vec2& g : t.grasps) radius = std::max(radius, g.norm());
  t.object_path.heading_scale = radius;
  t.object_path.prepare();
  check_path(doc, c);
  // The sweep (LoadFor::Sweep) places every robot on its grasp point itself
  // (study/sample_draw.hpp), whatever the file's platforms say.
  if (load_for == LoadFor::Run) check_start(doc, c);
  c.references.resize(c.robots.size());
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    // Only the speed of the placeholder path is used: the reference is the
    // grasp point on the object path (GraspReference).
    Path& path = c.references[i];
    path.kind = PathKind::SetPoint;
    path.target = object_point(t.object_path.poses.front(), t.grasps[i]);
    path.speed = t.object_path.speed;
  }
  return c;
}

}  // namespace

RunSpec coop_io::load_coop_document(const toml::table& doc, const std::string& source,
                                    const std::vector<Override>& overrides, LoadFor load_for) {
  return build_coop(doc, source, overrides, load_for);
}

}  // namespace mm

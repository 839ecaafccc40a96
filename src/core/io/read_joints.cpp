#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kTypeChoice = "\"revolute\" or \"prismatic\"";
// Why joint 1 is special: the controller wraps q1, so limits would be meaningless.
const std::string kWhyQ1 = "q1 is unconstrained, it lives on the circle";

JointType read_type(const TableReader& j, int index) {
  const std::string type = j.required_string("type", kTypeChoice);
  if (type != "revolute" && type != "prismatic") j.fail_value("type", "expected " + kTypeChoice);
  if (index == 0 && type != "revolute") j.fail_value("type", "joint 1 must be revolute: " + kWhyQ1);
  return type == "revolute" ? JointType::Revolute : JointType::Prismatic;
}

void check_limits(const TableReader& j, int index, const Joint& joint) {
  if (index == 0) {
    for (std::string_view key : {"min", "max"}) {
      if (j.has(key)) j.fail_value(key, "joint 1 takes no limits: " + kWhyQ1);
    }
  }
  if (joint.type == JointType::Prismatic) {
    for (std::string_view key : {"min", "max"}) {
      if (!j.has(key)) j.fail_key(key, "missing; a prismatic joint needs both min and max");
    }
  }
  if (joint.has_min() && joint.has_max() && !(joint.min < joint.max)) {
    j.fail_value("min", "must be < max = " + number_text(joint.max));
  }
}

// q0 and q_star must lie within the joint's limits.
void check_inside(const TableReader& j, std::string_view key, double q, const Joint& joint, int index) {
  if (q >= joint.min && q <= joint.max) return;
  const std::string range = "outside [min, max] = [" + number_text(joint.min) + ", " + number_text(joint.max) +
                            "] of joint " + std::to_string(index + 1);
  if (j.has(key)) j.fail_value(key, range);
  j.fail_key(key, "the default " + number_text(q) + " is " + range);
}

// parent = K: the 1-based number of the joint whose link end this joint
// sits on; by default the joint before it (a serial chain). Whether the
// parents make a tree (no cycle, parents first) is checked once every
// joint is read.
int read_parent(const TableReader& j, int index, int n) {
  if (!j.has("parent")) return index - 1;
  if (index == 0) {
    j.fail_value("parent", "joint 1 is the root and sits on the platform mount; it takes no parent");
  }
  const toml::value<std::int64_t>* k = j.get("parent")->as_integer();
  if (k == nullptr) j.fail_value("parent", "expected a joint number (an integer, joints count from 1)");
  const std::int64_t parent = k->get();
  if (parent < 1 || parent > n) {
    j.fail_value("parent", "joint " + std::to_string(index + 1) + ": parent " + std::to_string(parent) +
                               " does not exist (joints are numbered 1 to " + std::to_string(n) +
                               "; only joint 1 sits on the platform)");
  }
  return static_cast<int>(parent) - 1;
}

void read_joint(const TableReader& j, int index, Scenario& out, std::optional<double>& rate) {
  j.check_keys(section_keys("joints"));
  Joint joint;
  joint.type = read_type(j, index);
  joint.length = j.required_number("length", "link length [m], >= 0");
  if (joint.length < 0.0) j.fail_value("length", "must be >= 0");
  joint.min = j.number("min", -kInf);
  joint.max = j.number("max", kInf);
  check_limits(j, index, joint);

  const double q0 = j.number("q0", 0.0);
  const double q_star = j.number("q_star", q0);
  check_inside(j, "q0", q0, joint, index);
  check_inside(j, "q_star", q_star, joint, index);
  if (j.has("u_q_max")) rate = j.positive("u_q_max", 0.0);

  out.robot.joints[static_cast<std::size_t>(index)] = joint;
  out.robot.parent[static_cast<std::size_t>(index)] = read_parent(j, index, out.robot.n);
  // q1 lives on the circle (the only joint that wraps): keep it in (-pi, pi].
  out.initial.q[index] = index == 0 ? wrap_angle(q0) : q0;
  out.controller.q_star[index] = q_star;
}

}  // namespace

JointRateLimits read_joints(const TableReader& root, Scenario& out) {
  const toml::node* node = root.get("joints");
  if (node == nullptr) {
    root.fail_key("joints", "missing; at least one [[joints]] table is required");
  }
  const toml::array* joints = node->as_array();
  if (joints == nullptr) root.fail_value("joints", "expected [[joints]] tables");
  if (joints->empty()) root.fail_value("joints", "no joints given, at least 1 is required");
  const int n = static_cast<int>(joints->size());
  if (n > kMaxJoints) {
    root.fail_key("joints",
                  std::to_string(n) + " joints given, at most " + std::to_string(kMaxJoints) + " are supported");
  }

  out.robot.n = n;
  out.initial.q.resize(n);
  out.controller.q_star.resize(n);
  JointRateLimits rates(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const toml::node& element = *joints->get(static_cast<std::size_t>(i));
    // joints.1 for the first (core/model/robot.hpp); under robots.I in a cooperative file.
    const std::string path = root.key_path("joints") + "." + std::to_string(i + 1);
    const toml::table* table = element.as_table();
    if (table == nullptr) fail_at(element, path, root.source(), "expected a table ([[joints]])");
    read_joint(TableReader(*table, path, root.source()), i, out, rates[static_cast<std::size_t>(i)]);
  }
  if (const std::optional<TreeError> e = check_tree(out.robot)) {
    const TableReader joint(*joints->get(static_cast<std::size_t>(e->joint))->as_table(),
                            root.key_path("joints") + "." + std::to_string(e->joint + 1), root.source());
    if (joint.has("parent")) joint.fail_value("parent", e->message);
    joint.fail_key("parent", e->message);
  }
  return rates;
}

}  // namespace mm::scenario_io

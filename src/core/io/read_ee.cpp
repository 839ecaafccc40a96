// [ee] tips = [K, ...]: the tips whose mean is the operational point, and
// the robot's tree weights (build_tree) from them and the joints' parents.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

// "joints 3 and 5" / "joints 2, 4 and 6": the tips there are, for messages.
std::string tip_list(const Robot& robot) {
  std::string list;
  int count = 0;
  for (int i = 0; i < robot.n; ++i) {
    if (!robot.is_tip(i)) continue;
    list += (count > 0 ? ", " : "") + std::to_string(i + 1);
    ++count;
  }
  return (count == 1 ? "joint " : "joints ") + list;
}

// The first joint that sits on joint i, for messages.
int first_child(const Robot& robot, int i) {
  for (int c = i + 1; c < robot.n; ++c) {
    if (robot.parent[c] == i) return c;
  }
  return -1;
}

void read_tips(const TableReader& root, Robot& robot) {
  const std::optional<TableReader> ee = root.child("ee");
  if (!ee) return;
  ee->check_keys(section_keys("ee"));
  const toml::array& tips = ee->required_array("tips", "the joints whose link ends (tips) the EE is the mean of");
  if (tips.empty()) ee->fail_value("tips", "names no tip; list at least one of " + tip_list(robot));
  for (std::size_t t = 0; t < tips.size(); ++t) {
    const toml::node& node = *tips.get(t);
    const std::string key = ee->key_path("tips") + "." + std::to_string(t);
    const toml::value<std::int64_t>* k = node.as_integer();
    if (k == nullptr) fail_at(node, key, root.source(), "expected a joint number (an integer, joints count from 1)");
    const std::int64_t joint = k->get();
    if (joint < 1 || joint > robot.n) {
      fail_at(node, key, root.source(),
              "joint " + std::to_string(joint) + " does not exist (joints are numbered 1 to " +
                  std::to_string(robot.n) + "); the tips are " + tip_list(robot));
    }
    const int i = static_cast<int>(joint) - 1;
    if (!robot.is_tip(i)) {
      fail_at(node, key, root.source(),
              "joint " + std::to_string(joint) + " is no tip: joint " + std::to_string(first_child(robot, i) + 1) +
                  " sits on its link; the tips are " + tip_list(robot));
    }
    if ((robot.ee_tips >> i) & 1u)
      fail_at(node, key, root.source(), "joint " + std::to_string(joint) + " is listed twice");
    robot.ee_tips |= 1u << i;
  }
}

}  // namespace

void read_ee(const TableReader& root, Scenario& out) {
  Robot& robot = out.robot;
  robot.ee_tips = 0;
  read_tips(root, robot);
  build_tree(robot);
}

}  // namespace mm::scenario_io

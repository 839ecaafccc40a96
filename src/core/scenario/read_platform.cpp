#include <array>
#include <string_view>

#include "core/scenario/sections.hpp"

namespace mm::scenario_io {

namespace {

struct PoseKey {
  std::string_view name;
  double State::*field;
};

constexpr PoseKey kPoseKeys[] = {
    {"x", &State::x},
    {"y", &State::y},
    {"theta", &State::theta},
};

constexpr std::array<std::string_view, 4> kPlatformKeys = {"x", "y", "theta", "joint_offset"};

}  // namespace

void read_platform(const TableReader& root, Scenario& out) {
  const TableReader platform = root.child_or_empty("platform");
  platform.check_keys(kPlatformKeys);
  for (const PoseKey& k : kPoseKeys) out.initial.*k.field = platform.number(k.name, 0.0);
  out.robot.joint_offset = platform.number("joint_offset", 0.0);
}

}  // namespace mm::scenario_io

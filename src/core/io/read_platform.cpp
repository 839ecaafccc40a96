#include <array>
#include <string_view>

#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"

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

}  // namespace

void read_platform(const TableReader& root, Scenario& out) {
  const TableReader platform = root.child_or_empty("platform");
  platform.check_keys(section_keys("platform"));
  for (const PoseKey& k : kPoseKeys) out.initial.*k.field = platform.number(k.name, 0.0);
  // Headings live on the circle; a huge angle would cost sin/cos precision.
  out.initial.theta = wrap_angle(out.initial.theta);
  out.robot.joint_offset = platform.number("joint_offset", 0.0);
  // The outline only shapes the Box2D bodies and the picture [m].
  BodySpec& b = out.body;
  b.chassis_length = platform.positive("length", b.chassis_length);
  b.chassis_width = platform.positive("width", b.chassis_width);
  b.wheel_radius = platform.positive("wheel_radius", b.wheel_radius);
  b.wheel_width = platform.positive("wheel_width", b.wheel_width);
  b.link_width = platform.positive("link_width", b.link_width);
}

}  // namespace mm::scenario_io

#include "world/world_impl.hpp"

namespace mm {

// The part in the low byte, the index above it.
b2FixtureUserData make_tag(Part part, int index) {
  b2FixtureUserData data;
  data.pointer = static_cast<std::uintptr_t>(part) | (static_cast<std::uintptr_t>(index) << 8);
  return data;
}

PartTag tag_of(const b2Fixture* fixture) {
  // Box2D 2.4.1 has no const GetUserData(); reading it changes nothing.
  const std::uintptr_t v = const_cast<b2Fixture*>(fixture)->GetUserData().pointer;
  return {static_cast<Part>(v & 0xffu), static_cast<int>(v >> 8)};
}

}  // namespace mm

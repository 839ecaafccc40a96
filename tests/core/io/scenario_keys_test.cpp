// The loader's key table (core/io/scenario_keys.hpp): the defaults it
// documents are the specs' own, the loader checks keys against it, and a
// section the readers ask for exists.
#include "core/io/scenario_keys.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/path/pose_path.hpp"
#include "core/path/reference.hpp"
#include "core/spec/transport_spec.hpp"
#include "core/spec/world_spec.hpp"
#include "core/util/input_error.hpp"
#include "core/util/number_text.hpp"

namespace mm {
namespace {

using scenario_io::KeySection;
using scenario_io::scenario_key_sections;
using scenario_io::ScenarioKey;
using scenario_io::section_keys;

const ScenarioKey& key_of(std::string_view section, std::string_view name) {
  for (const KeySection& s : scenario_key_sections()) {
    if (s.id != section) continue;
    for (const ScenarioKey& k : s.keys) {
      if (k.name == name) return k;
    }
  }
  throw std::logic_error("no key " + std::string(section) + "." + std::string(name));
}

std::string fallback(std::string_view section, std::string_view name) {
  return std::string(key_of(section, name).fallback);
}

std::string pair_text(const Vec2& v) { return "[" + number_text(v.x()) + ", " + number_text(v.y()) + "]"; }

TEST(ScenarioKeys, DocumentedDefaultsAreTheSpecsOwn) {
  const BodySpec body;
  EXPECT_EQ(fallback("platform", "length"), number_text(body.chassis_length));
  EXPECT_EQ(fallback("platform", "width"), number_text(body.chassis_width));
  EXPECT_EQ(fallback("platform", "wheel_radius"), number_text(body.wheel_radius));
  EXPECT_EQ(fallback("platform", "wheel_width"), number_text(body.wheel_width));
  EXPECT_EQ(fallback("platform", "link_width"), number_text(body.link_width));
  const PropSpec prop;
  EXPECT_EQ(fallback("props", "size"), pair_text(prop.size));
  EXPECT_EQ(fallback("props", "radius"), number_text(prop.radius));
  EXPECT_EQ(fallback("props", "density"), number_text(prop.density));
  EXPECT_EQ(fallback("props", "friction"), number_text(prop.friction));
  EXPECT_EQ(fallback("props", "damping"), number_text(prop.damping));
  EXPECT_EQ(fallback("walls", "size"), pair_text(WallSpec{}.size));
  const PushSpec push;
  EXPECT_EQ(fallback("push", "tolerance"), number_text(push.tolerance));
  EXPECT_EQ(fallback("push", "press"), number_text(push.press));
  EXPECT_EQ(fallback("push", "target_speed"), number_text(push.target_speed));
  const Path path;
  for (const char* kind : {"path.circle", "path.lemniscate", "path.polyline"}) {
    EXPECT_EQ(fallback(kind, "speed"), number_text(path.speed)) << kind;
  }
  const ObjectSpec object;
  for (const char* shape : {"object.box", "object.polygon"}) {
    EXPECT_EQ(fallback(shape, "mass"), number_text(object.mass)) << shape;
    EXPECT_EQ(fallback(shape, "damping"), number_text(object.damping)) << shape;
  }
  EXPECT_EQ(fallback("object.box", "size"), pair_text(object.size));
  EXPECT_EQ(fallback("object_path", "speed"), number_text(PosePath{}.speed));
}

TEST(ScenarioKeys, EachSectionIsListedOnceWithDistinctKeys) {
  std::set<std::string_view> ids;
  for (const KeySection& s : scenario_key_sections()) {
    EXPECT_TRUE(ids.insert(s.id).second) << s.id;
    EXPECT_FALSE(s.heading.empty()) << s.id;
    EXPECT_FALSE(s.intro.empty()) << s.id;
    std::set<std::string_view> names;
    for (const ScenarioKey& k : s.keys) {
      EXPECT_TRUE(names.insert(k.name).second) << s.id << "." << k.name;
      EXPECT_FALSE(k.value.empty() || k.fallback.empty() || k.meaning.empty()) << s.id << "." << k.name;
    }
    EXPECT_EQ(section_keys(s.id).size(), s.keys.size()) << s.id;
  }
  EXPECT_THROW(section_keys("no_such_section"), std::logic_error);
}

// The loader's unknown-key check reads the table: a key the table lists
// is taken, one it does not is refused with the table's closest key.
TEST(ScenarioKeys, TheLoaderChecksKeysAgainstTheTable) {
  EXPECT_NO_THROW(load_scenario_arg("paper_3r", {{"platform.link_width", "0.08"}}));
  try {
    load_scenario_arg("paper_3r", {{"platform.link_widht", "0.08"}});
    FAIL() << "a misspelt [platform] key was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'platform.link_widht'; did you mean 'link_width'?"),
              std::string::npos)
        << e.what();
  }
  try {
    load_run_arg("coop_bar", {{"object.mas", "3"}});
    FAIL() << "a misspelt [object] key was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'mass'?"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mm

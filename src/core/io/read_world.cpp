#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

// Calls read(table, index) for each table of the array at key.
template <typename Read>
void each_table(const TableReader& root, std::string_view key, std::string_view what, Read read) {
  const toml::node* node = root.get(key);
  if (node == nullptr) return;
  const toml::array* array = node->as_array();
  if (array == nullptr) root.fail_value(key, "expected [[" + std::string(key) + "]] tables");
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string path = std::string(key) + "." + std::to_string(i);
    const toml::node& element = *array->get(i);
    const toml::table* table = element.as_table();
    if (table == nullptr) fail_at(element, path, root.source(), "expected a table (" + std::string(what) + ")");
    read(TableReader(*table, path, root.source()));
  }
}

// x then y, in that order (argument evaluation order is unspecified).
Vec2 required_position(const TableReader& t) {
  const double x = t.required_number("x", "centre x [m]");
  const double y = t.required_number("y", "centre y [m]");
  return {x, y};
}

Vec2 positive_size(const TableReader& t, Vec2 fallback) {
  if (!t.has("size")) return fallback;
  const Vec2 v = to_vec2(*t.get("size"), t.key_path("size"), t.source());
  if (v.x() <= 0.0 || v.y() <= 0.0) t.fail_value("size", "width and height must be > 0");
  return v;
}

PropSpec read_prop(const TableReader& t) {
  t.check_keys(section_keys("props"), "a prop");
  PropSpec p;
  p.name = t.optional_string("name").value_or("");
  const std::string shape = t.optional_string("shape").value_or("box");
  if (shape == "box") {
    p.shape = PropShape::Box;
    p.size = positive_size(t, p.size);
  } else if (shape == "disc") {
    p.shape = PropShape::Disc;
    p.radius = t.positive("radius", p.radius);
  } else {
    t.fail_value("shape", "expected \"box\" or \"disc\"");
  }
  p.position = required_position(t);
  p.angle = t.number("angle", 0.0);
  p.density = t.positive("density", p.density);
  p.friction = t.number("friction", p.friction);
  if (p.friction < 0.0) t.fail_value("friction", "must be >= 0");
  p.damping = t.number("damping", p.damping);
  if (p.damping < 0.0) t.fail_value("damping", "must be >= 0");
  return p;
}

WallSpec read_wall(const TableReader& t) {
  t.check_keys(section_keys("walls"), "a wall");
  WallSpec w;
  const std::string shape = t.optional_string("shape").value_or("segment");
  if (shape == "segment") {
    w.shape = WallShape::Segment;
    for (std::string_view k : {"from", "to"}) {
      if (!t.has(k)) t.fail_key(k, "missing; a segment wall needs from = [x, y] and to = [x, y]");
    }
    w.from = to_vec2(*t.get("from"), t.key_path("from"), t.source());
    w.to = to_vec2(*t.get("to"), t.key_path("to"), t.source());
    if ((w.to - w.from).norm() < 1e-6) t.fail_value("to", "a segment wall needs two distinct end points");
  } else if (shape == "box") {
    w.shape = WallShape::Box;
    w.position = required_position(t);
    w.size = positive_size(t, w.size);
    w.angle = t.number("angle", 0.0);
  } else {
    t.fail_value("shape", "expected \"segment\" or \"box\"");
  }
  return w;
}

}  // namespace

void read_world(const TableReader& root, Scenario& out) {
  each_table(root, "props", "[[props]]", [&](const TableReader& t) {
    PropSpec p = read_prop(t);
    for (const PropSpec& other : out.world.props) {
      if (!p.name.empty() && other.name == p.name) t.fail_value("name", "another prop has this name");
    }
    out.world.props.push_back(std::move(p));
  });
  each_table(root, "walls", "[[walls]]", [&](const TableReader& t) { out.world.walls.push_back(read_wall(t)); });
}

}  // namespace mm::scenario_io

#include <array>
#include <string>
#include <string_view>

#include "core/io/scenario_keys.hpp"
#include "core/io/coop_sections.hpp"

namespace mm::coop_io {

using scenario_io::TableReader;

namespace {

// Shoelace area: > 0 for counter-clockwise vertices [m^2].
double signed_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) a += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * a;
}

void read_polygon(const TableReader& o, ObjectSpec& out) {
  const toml::array& vertices = o.required_array("vertices", "corners [[x, y], ...] in the object frame");
  if (vertices.size() < 3 || vertices.size() > 8) o.fail_value("vertices", "a polygon needs 3 to 8 vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    out.vertices.push_back(
        scenario_io::to_vec2(*vertices.get(i), o.key_path("vertices") + "." + std::to_string(i), o.source()));
  }
  // Box2D takes convex counter-clockwise polygons with some area.
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    const Vec2& a = out.vertices[i];
    const Vec2& b = out.vertices[(i + 1) % out.vertices.size()];
    const Vec2& c = out.vertices[(i + 2) % out.vertices.size()];
    if (cross(b - a, c - b) <= 1e-9) o.fail_value("vertices", "must be convex and counter-clockwise");
  }
  if (signed_area(out.vertices) < 1e-4) o.fail_value("vertices", "the polygon's area must be >= 1e-4 m^2");
}

}  // namespace

void read_object(const TableReader& root, ObjectSpec& out) {
  const TableReader o = root.child_or_empty("object");
  const std::string shape = o.optional_string("shape").value_or("box");
  if (shape == "box") {
    o.check_keys(scenario_io::section_keys("object.box"), "a box object");
    out.shape = ObjectShape::Box;
    if (o.has("size")) out.size = scenario_io::to_vec2(*o.get("size"), o.key_path("size"), o.source());
    if (!(out.size.x() > 0.0 && out.size.y() > 0.0)) o.fail_value("size", "width and height must be > 0");
  } else if (shape == "polygon") {
    o.check_keys(scenario_io::section_keys("object.polygon"), "a polygon object");
    out.shape = ObjectShape::Polygon;
    read_polygon(o, out);
  } else {
    o.fail_value("shape", "expected \"box\" or \"polygon\"");
  }
  out.mass = o.positive("mass", out.mass);
  out.damping = o.positive("damping", out.damping);
}

void read_object_path(const TableReader& root, PosePath& out) {
  const std::optional<TableReader> p = root.child("object_path");
  if (!p) root.fail_key("object_path", "missing; required: the object's reference poses");
  p->check_keys(scenario_io::section_keys("object_path"), "an object path");
  const std::string type = p->optional_string("type").value_or("polyline");
  if (type != "polyline") p->fail_value("type", "expected \"polyline\"");
  const toml::array& poses = p->required_array("poses", "object poses [[x, y, heading], ...]");
  if (poses.size() < 2) p->fail_value("poses", "an object path needs at least 2 poses");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string key = p->key_path("poses") + "." + std::to_string(i);
    const toml::array* pose = poses.get(i)->as_array();
    if (pose == nullptr || pose->size() != 3)
      scenario_io::fail_at(*poses.get(i), key, p->source(), "expected [x, y, heading]");
    Pose2 q;
    q.p = Vec2(scenario_io::to_number(*pose->get(0), key + ".0", p->source()),
               scenario_io::to_number(*pose->get(1), key + ".1", p->source()));
    q.phi = scenario_io::to_number(*pose->get(2), key + ".2", p->source());
    out.poses.push_back(q);
  }
  out.speed = p->positive("speed", out.speed);
}

}  // namespace mm::coop_io

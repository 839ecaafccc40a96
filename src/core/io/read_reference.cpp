#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/scenario_keys.hpp"
#include "core/io/closest_key.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

// laps > 0: an open path of that many laps, whose reference stops at the
// end; absent: the path repeats for ever.
void read_laps(const TableReader& p, Path& path) {
  if (!p.has("laps")) return;
  path.laps = p.positive("laps", 1.0);
  if (path.laps > 1e6) p.fail_value("laps", "must be <= 1e6");
}

void read_circle(const TableReader& p, Path& path) {
  if (!p.has("center")) p.fail_key("center", "missing; required: circle centre [x, y]");
  path.center = to_vec2(*p.get("center"), p.key_path("center"), p.source());
  path.radius = p.required_positive("radius", "circle radius [m], > 0");
  // s / radius is the angle: a vanishing radius would overflow it.
  if (path.radius < 1e-3) p.fail_value("radius", "must be >= 0.001 m");
  path.start_angle = p.number("start_angle", 0.0);
  path.speed = p.positive("speed", path.speed);
  read_laps(p, path);
}

// A figure-8 (Gerono's lemniscate), parametrised by arc length.
void read_lemniscate(const TableReader& p, Path& path) {
  if (!p.has("center")) p.fail_key("center", "missing; required: lemniscate centre [x, y]");
  path.center = to_vec2(*p.get("center"), p.key_path("center"), p.source());
  path.size = p.required_positive("size", "half-width of the figure-8 [m], > 0");
  // Its tightest bend has radius about size / 4.79: a tiny one cannot be followed.
  if (path.size < 1e-2) p.fail_value("size", "must be >= 0.01 m");
  path.angle = p.number("angle", 0.0);
  path.speed = p.positive("speed", path.speed);
  read_laps(p, path);
}

void read_polyline(const TableReader& p, Path& path) {
  const toml::array& points = p.required_array("points", "vertices [[x, y], ...]");
  if (points.size() < 2) p.fail_value("points", "a polyline needs at least 2 points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = p.key_path("points") + "." + std::to_string(i);
    path.points.push_back(to_vec2(*points.get(i), key, p.source()));
  }
  double length = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i) length += (path.points[i] - path.points[i - 1]).norm();
  if (length < 1e-6) p.fail_value("points", "the points are all the same: use [target] for a set-point");
  path.speed = p.positive("speed", path.speed);
  path.loop = p.boolean("loop", false);
}

// The kinds of [path]; each accepts only its own keys. A new kind is one entry.
struct PathType {
  std::string_view name;
  PathKind kind;
  std::string_view keys;  // its section of core/io/scenario_keys.cpp
  void (*read)(const TableReader&, Path&);
};

const std::vector<PathType>& path_types() {
  static const std::vector<PathType> types = {
      {"circle", PathKind::Circle, "path.circle", read_circle},
      {"lemniscate", PathKind::Lemniscate, "path.lemniscate", read_lemniscate},
      {"polyline", PathKind::Polyline, "path.polyline", read_polyline},
  };
  return types;
}

// "circle" or "polyline", from the table above.
std::string type_choice(const std::vector<std::string_view>& names) {
  std::string choice;
  for (std::size_t i = 0; i < names.size(); ++i) {
    choice += i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ");
    choice.append(1, '"').append(names[i]).append(1, '"');
  }
  return choice;
}

void read_path(const TableReader& p, Path& path) {
  std::vector<std::string_view> names;
  for (const PathType& t : path_types()) names.push_back(t.name);
  const std::string choice = type_choice(names);

  const std::string type = p.required_string("type", choice);
  for (const PathType& t : path_types()) {
    if (t.name != type) continue;
    p.check_keys(section_keys(t.keys), "a " + type + " path");
    path.kind = t.kind;
    t.read(p, path);
    return;
  }
  std::string rule = "unknown path type, expected " + choice;
  if (const auto suggestion = closest_key(type, names)) {
    rule += "; did you mean '" + *suggestion + "'?";
  }
  p.fail_value("type", rule);
}

void read_target(const TableReader& t, Path& path) {
  t.check_keys(section_keys("target"));
  path.kind = PathKind::SetPoint;
  const double x = t.number("x", 0.0);  // x first: its error comes first
  path.target = Vec2(x, t.number("y", 0.0));
}

}  // namespace

void read_reference(const TableReader& root, Scenario& out) {
  const std::optional<TableReader> target = root.child("target");
  const std::optional<TableReader> path = root.child("path");
  if (target && path) root.fail_value("path", "give either [target] or [path], not both");
  if (path) {
    read_path(*path, out.path);
  } else {
    read_target(root.child_or_empty("target"), out.path);
  }
  out.path.prepare();
}

}  // namespace mm::scenario_io

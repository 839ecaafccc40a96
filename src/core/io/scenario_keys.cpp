#include "core/io/scenario_keys.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace mm::scenario_io {

namespace {

// The defaults written here are those of the specs the readers fill
// (core/spec/world_spec.hpp, transport_spec.hpp, core/path/reference.hpp,
// pose_path.hpp); scenario_keys_test checks them against a loaded file.
std::vector<KeySection> make_sections() {
  return {
      {"top",
       "Top level",
       "A single-robot file. Every table but `[[joints]]` is optional; `[target]` and `[path]` exclude each other. "
       "A file with `[[robots]]` is a cooperative file (below).",
       {
           {"name", "string", "the file's name", "Shown in the window's title and the summary."},
           {"platform", "table", "–", "The platform's pose and outline."},
           {"joints", "array of tables", "required", "The arm: 1 to 8 `[[joints]]`, parents first."},
           {"constraints", "table", "–", "Linear joint limits `A q <= b` on top of the box limits."},
           {"target", "table", "x = 0, y = 0", "A set-point reference."},
           {"path", "table", "–", "A path reference instead of `[target]`."},
           {"controller", "table", "–", "The controller's keys (below, from the parameter table)."},
           {"sim", "table", "–", "The simulation's keys (below, from the parameter table)."},
           {"props", "array of tables", "–", "Dynamic bodies of the Box2D world the robot pushes."},
           {"walls", "array of tables", "–", "Static bodies; the robot may sweep through them (counted and shown)."},
           {"ee", "table", "–", "Which tips of a tree the operational point (EE) is the mean of."},
           {"push", "table", "–", "A task: the EE pushes a named prop to a goal."},
       }},
      {"platform",
       "[platform]",
       "The unicycle platform: its initial pose (of the axle midpoint `p_m`) and its outline. The outline only "
       "shapes the Box2D bodies and the picture.",
       {
           {"x", "number [m]", "0", "Initial x of the axle midpoint, world frame."},
           {"y", "number [m]", "0", "Initial y of the axle midpoint."},
           {"theta", "number [rad]", "0", "Initial heading (wrapped to (-π, π])."},
           {"joint_offset", "number [m]", "0", "The first joint sits at `p_m + d R e2` (signed, along the axle)."},
           {"length", "number [m], > 0", "0.5", "Chassis length."},
           {"width", "number [m], > 0", "0.4", "Chassis width."},
           {"wheel_radius", "number [m], > 0", "0.1", "Wheel radius."},
           {"wheel_width", "number [m], > 0", "0.05", "Wheel width."},
           {"link_width", "number [m], > 0", "0.06", "Diameter of every link's capsule."},
       }},
      {"joints",
       "[[joints]]",
       "One table per joint, 1 to 8, numbered from 1 in the order given. Joint 1 is revolute, unlimited, and the "
       "only one on the platform; a joint's parent must come before it. In `--set`, `--vary` and messages "
       "the joints count from 1, as q1 .. qn do: `joints.2.min` is q2's, `controller.u_q_max.2` (an array) is "
       "q2's rate, and `joints.0` names none. Robots (`robots.0`) and every other array (path points, rows "
       "of `A`, a row's entries) count from 0.",
       {
           {"type", "\"revolute\" or \"prismatic\"", "required",
            "A prismatic joint extends `length + q` along its link's heading."},
           {"length", "number [m], >= 0", "required", "Link length."},
           {"min", "number [rad or m]", "none (unlimited)",
            "Lower limit; not on joint 1; a prismatic joint needs both limits."},
           {"max", "number [rad or m]", "none (unlimited)", "Upper limit; must exceed `min`."},
           {"q0", "number [rad or m]", "0", "Initial value, inside `[min, max]`."},
           {"q_star", "number [rad or m]", "q0", "`q*`, the configuration the m mode returns to."},
           {"u_q_max", "number [rad/s or m/s], > 0", "controller.u_q_max",
            "This joint's rate bound, over `[controller]`'s."},
           {"parent", "integer, 1-based", "the joint before it",
            "The joint whose link end this one sits on (a tree); not on joint 1."},
       }},
      {"constraints",
       "[constraints]",
       "Linear limits `A q <= b` (at most 16 rows) on top of the box limits; `F` is then a polytope.",
       {
           {"A", "array of rows of n numbers", "required",
            "Row k is `A_k`; its first entry must be 0 (q1 is unconstrained); no zero row."},
           {"b", "array of numbers", "required", "One right-hand side per row of `A`."},
       }},
      {"ee",
       "[ee]",
       "For trees: the operational point (\"EE\") is the mean of the listed tips' link ends.",
       {
           {"tips", "array of joint numbers, 1-based", "every tip",
            "Tips (joints no other joint sits on), each once, at least one."},
       }},
      {"target",
       "[target]",
       "A set-point: the EE goes there and stays.",
       {
           {"x", "number [m]", "0", "Target x, world frame."},
           {"y", "number [m]", "0", "Target y."},
       }},
      {"path.circle",
       "[path], type = \"circle\"",
       "`s` is arc length [m]; it advances at `speed` only in e (Remark 3). Without `laps` the path repeats for "
       "ever.",
       {
           {"type", "\"circle\"", "required", "The kind of path."},
           {"center", "[x, y] [m]", "required", "Centre."},
           {"radius", "number [m], >= 0.001", "required", "Radius."},
           {"start_angle", "number [rad]", "0", "Polar angle of `s = 0`."},
           {"speed", "number [m/s], > 0", "0.2", "`ds/dt` while `s` advances."},
           {"laps", "number, > 0, <= 1e6", "none (repeat)",
            "An open path of that many laps; the reference slows to rest at its end."},
       }},
      {"path.lemniscate",
       "[path], type = \"lemniscate\"",
       "A figure-8, Gerono's lemniscate `(a sin t, a sin t cos t)` with `a = size`, by arc length.",
       {
           {"type", "\"lemniscate\"", "required", "The kind of path."},
           {"center", "[x, y] [m]", "required", "Centre (the crossing point, where `s = 0`)."},
           {"size", "number [m], >= 0.01", "required", "Half-width `a`; the half-height is `a/2`."},
           {"angle", "number [rad]", "0", "Rotation about `center`."},
           {"speed", "number [m/s], > 0", "0.2", "`ds/dt` while `s` advances."},
           {"laps", "number, > 0, <= 1e6", "none (repeat)", "An open path of that many laps."},
       }},
      {"path.polyline",
       "[path], type = \"polyline\"",
       "Straight segments through the points.",
       {
           {"type", "\"polyline\"", "required", "The kind of path."},
           {"points", "[[x, y], ...] [m], at least 2", "required", "The vertices, not all the same."},
           {"speed", "number [m/s], > 0", "0.2", "`ds/dt` while `s` advances."},
           {"loop", "true or false", "false", "Close the polyline and repeat; otherwise it stops at the end."},
       }},
      {"props",
       "[[props]]",
       "Any number of dynamic bodies, pushed by the robot (Box2D, top view: no gravity).",
       {
           {"name", "string, unique", "none", "The name `[push]` refers to."},
           {"shape", "\"box\" or \"disc\"", "\"box\"", "Its shape."},
           {"size", "[w, h] [m], > 0", "[0.3, 0.3]", "A box's width and height."},
           {"radius", "number [m], > 0", "0.15", "A disc's radius."},
           {"x", "number [m]", "required", "Centre x."},
           {"y", "number [m]", "required", "Centre y."},
           {"angle", "number [rad]", "0", "Initial angle."},
           {"density", "number [kg/m^2], > 0", "1", "Density."},
           {"friction", "number, >= 0", "0.5", "Coulomb coefficient against the robot and other props."},
           {"damping", "number [1/s], >= 0", "2", "The floor's drag, linear and angular."},
       }},
      {"walls",
       "[[walls]]",
       "Any number of static bodies: a segment, or a box.",
       {
           {"shape", "\"segment\" or \"box\"", "\"segment\"", "Its shape."},
           {"from", "[x, y] [m]", "required (segment)", "One end of a segment."},
           {"to", "[x, y] [m]", "required (segment)", "The other end, distinct from `from`."},
           {"x", "number [m]", "required (box)", "A box's centre x."},
           {"y", "number [m]", "required (box)", "A box's centre y."},
           {"size", "[w, h] [m], > 0", "[1, 0.1]", "A box's width and height."},
           {"angle", "number [rad]", "0", "A box's angle."},
       }},
      {"push",
       "[push]",
       "The EE pushes a named prop to a goal: the task moves the EE's set-point (so no `[path]`).",
       {
           {"prop", "string", "required", "The `name` of a `[[props]]` entry."},
           {"goal", "[x, y] [m]", "required", "Where the prop's centre should go."},
           {"tolerance", "number [m], > 0", "0.05", "Done when the centre is this close to the goal."},
           {"press", "number [m], 0 < press <= 0.1", "0.05", "How far the set-point sits inside the prop."},
           {"target_speed", "number [m/s], < controller.v_e_max", "0.3", "The set-point's speed bound."},
       }},
      {"coop.top",
       "Top level of a cooperative file",
       "Two or more robots carry one object; `[target]`, `[path]`, `[[props]]` and `[[walls]]` are not taken. In "
       "messages and `--set`, robot entries count from 0: `robots.1.controller.rho_switch`.",
       {
           {"name", "string", "the file's name", "Shown in the window's title and the summary."},
           {"robots", "array of tables", "required", "2 to 8 `[[robots]]` entries."},
           {"object", "table", "a box", "The carried object."},
           {"object_path", "table", "required", "The object's reference poses."},
           {"sim", "table", "–", "Shared by every robot: `dt`, `duration`, `tolerance`."},
       }},
      {"robots",
       "[[robots]]",
       "One robot: the robot tables of a single-robot file, under `robots.`, and its grasp point. A carrier is a "
       "serial chain; its EE must start on its grasp point.",
       {
           {"platform", "table", "–", "As `[platform]`."},
           {"joints", "array of tables", "required", "As `[[joints]]`, without `parent`."},
           {"constraints", "table", "–", "As `[constraints]`."},
           {"controller", "table", "–", "As `[controller]`, this robot's."},
           {"grasp", "[x, y] [m]", "required", "The grasp point, object frame, within the arm's reach."},
       }},
      {"object.box",
       "[object], shape = \"box\"",
       "A rectangle, held by a revolute joint at each EE in the Box2D world.",
       {
           {"shape", "\"box\" or \"polygon\"", "\"box\"", "Its shape."},
           {"size", "[w, h] [m], > 0", "[1, 0.1]", "Width (along the object's x) and height."},
           {"mass", "number [kg], > 0", "2", "Mass, spread evenly over the shape."},
           {"damping", "number [1/s], > 0", "2", "The floor's drag, linear and angular."},
       }},
      {"object.polygon",
       "[object], shape = \"polygon\"",
       "A convex polygon.",
       {
           {"shape", "\"box\" or \"polygon\"", "\"box\"", "Its shape."},
           {"vertices", "[[x, y], ...] [m], 3 to 8", "required",
            "Corners in the object frame, convex, counter-clockwise, area >= 1e-4 m^2."},
           {"mass", "number [kg], > 0", "2", "Mass, spread evenly over the shape."},
           {"damping", "number [1/s], > 0", "2", "The floor's drag, linear and angular."},
       }},
      {"object_path",
       "[object_path]",
       "A polyline of object poses, each segment eased in and out, so the object rests at every vertex. `s` "
       "advances only while every robot is in e (or the first half of a transition out of it).",
       {
           {"type", "\"polyline\"", "\"polyline\"", "The kind of path."},
           {"poses", "[[x, y, heading], ...] [m, rad], at least 2", "required",
            "The object's reference poses; consecutive ones differ."},
           {"speed", "number [m/s], > 0", "0.1", "`ds/dt` while every robot is in e."},
       }},
  };
}

}  // namespace

const std::vector<KeySection>& scenario_key_sections() {
  static const std::vector<KeySection> sections = make_sections();
  return sections;
}

const std::vector<std::string_view>& section_keys(std::string_view id) {
  static const std::map<std::string_view, std::vector<std::string_view>> names = [] {
    std::map<std::string_view, std::vector<std::string_view>> m;
    for (const KeySection& s : scenario_key_sections()) {
      std::vector<std::string_view>& keys = m[s.id];
      for (const ScenarioKey& k : s.keys) keys.push_back(k.name);
    }
    return m;
  }();
  const auto it = names.find(id);
  if (it == names.end()) throw std::logic_error("no scenario key section '" + std::string(id) + "'");
  return it->second;
}

}  // namespace mm::scenario_io

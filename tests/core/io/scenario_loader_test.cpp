#include "core/io/scenario_loader.hpp"

#include <gtest/gtest.h>

#include "core/model/kinematics.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/util/input_error.hpp"

namespace mm {
namespace {

// ---- A small valid scenario, in pieces so that cases can drop or replace one ----

const std::string kHead = R"(name = "loader test"

[platform]
x = 1.0
y = 2.0
theta = 0.5
joint_offset = 0.1

)";

const std::string kJoint0 = R"([[joints]]
type = "revolute"
length = 0.7
q0 = 0.1

)";

const std::string kJoint1 = R"([[joints]]
type = "revolute"
length = 0.5
min = -2.0
max = 2.0
q0 = 0.5
q_star = 0.4

)";

const std::string kJoint2 = R"([[joints]]
type = "prismatic"
length = 0.2
min = 0.0
max = 1.2
q0 = 0.6
u_q_max = 0.5

)";

const std::string kTarget = R"([target]
x = 0.5
y = -0.5

)";

const std::string kTail = R"([controller]
rho = 5.0
platform_assist = false

[sim]
dt = 0.001
duration = 10.0
)";

const std::string kExtraJoint = "[[joints]]\ntype = \"revolute\"\nlength = 0.1\n\n";

const std::string kBase = kHead + kJoint0 + kJoint1 + kJoint2 + kTarget + kTail;
const std::string kSource = "test.toml";

// text with its one occurrence of from replaced by to.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' not in the base text";
  EXPECT_EQ(text.find(from, pos + 1), std::string::npos) << "'" << from << "' is not unique";
  if (pos == std::string::npos) return text;
  return text.substr(0, pos) + to + text.substr(pos + from.size());
}

// 1-based line of the first occurrence of needle in text.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << "'" << needle << "' not in the text";
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

Scenario load(const std::string& text, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  return load_scenario_text(text, kSource, overrides);
}

// ---- The shipped example ----

TEST(ScenarioLoader, ShippedPaperScenarioLoads) {
  const Scenario s = load_scenario_text(default_scenario_text(), "<built-in paper_3r>");
  EXPECT_EQ(s.source, "<built-in paper_3r>");
  EXPECT_EQ(s.name, "Paper example, section V");
  ASSERT_EQ(s.robot.n, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.robot.joints[static_cast<std::size_t>(i)].type, JointType::Revolute);
    EXPECT_DOUBLE_EQ(s.robot.joints[static_cast<std::size_t>(i)].length, 0.7);
  }
  EXPECT_FALSE(s.robot.joints[0].has_min());
  EXPECT_FALSE(s.robot.joints[0].has_max());
  EXPECT_DOUBLE_EQ(s.robot.joints[1].min, -2.0944);
  EXPECT_DOUBLE_EQ(s.robot.joints[2].max, 2.0944);
  EXPECT_EQ(s.robot.num_constraints(), 0);

  // The heading is a free choice; the platform must sit so that the paper's
  // p_e(0) = (2, 2) holds.
  ASSERT_EQ(s.initial.q.size(), 3);
  Kinematics k;
  compute_kinematics(s.robot, s.initial, k);
  EXPECT_NEAR(k.p_e.x(), 2.0, 1e-5);
  EXPECT_NEAR(k.p_e.y(), 2.0, 1e-5);
  EXPECT_DOUBLE_EQ(s.initial.q[0], 0.8);
  EXPECT_DOUBLE_EQ(s.initial.q[1], 1.5);
  EXPECT_DOUBLE_EQ(s.initial.q[2], 0.5);
  ASSERT_EQ(s.controller.q_star.size(), 3);
  EXPECT_DOUBLE_EQ(s.controller.q_star[1], 1.5);

  EXPECT_DOUBLE_EQ(s.controller.rho, 5.0);
  EXPECT_DOUBLE_EQ(s.controller.rho_switch, 4.0);
  EXPECT_DOUBLE_EQ(s.controller.eps_e, 0.05);
  EXPECT_DOUBLE_EQ(s.controller.eps_e_switch, 0.15);
  EXPECT_DOUBLE_EQ(s.controller.delta_p, 0.4);
  EXPECT_DOUBLE_EQ(s.controller.dtau_t, 0.05);
  EXPECT_FALSE(s.controller.platform_assist);
  ASSERT_EQ(s.controller.u_q_max.size(), 3);
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[2], 2.0);

  EXPECT_EQ(s.path.kind, PathKind::SetPoint);
  EXPECT_DOUBLE_EQ(s.path.target.norm(), 0.0);
  EXPECT_DOUBLE_EQ(s.sim.dt, 0.001);
  EXPECT_DOUBLE_EQ(s.sim.duration, 20.0);
  EXPECT_DOUBLE_EQ(s.sim.tolerance, 0.001);
}

TEST(ScenarioLoader, ArgumentResolution) {
  EXPECT_EQ(load_scenario_arg("").source, "<built-in paper_3r>");
  EXPECT_EQ(load_scenario_arg("paper_3r").robot.n, 3);
  try {
    load_scenario_arg("no_such_scenario");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_scenario'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("paper_3r"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario_file("/nonexistent/dir/x.toml"), InputError);
}

// ---- The base text and what the loader makes of it ----

TEST(ScenarioLoader, BaseTextLoads) {
  const Scenario s = load(kBase);
  EXPECT_EQ(s.name, "loader test");
  ASSERT_EQ(s.robot.n, 3);
  EXPECT_EQ(s.robot.joints[2].type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(s.robot.joints[2].length, 0.2);
  EXPECT_DOUBLE_EQ(s.robot.joint_offset, 0.1);
  EXPECT_DOUBLE_EQ(s.controller.q_star[0], 0.1);  // defaults to q0
  EXPECT_DOUBLE_EQ(s.controller.q_star[1], 0.4);
  // The joint's own u_q_max wins over the default for the others.
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[0], 2.0);
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[2], 0.5);
  EXPECT_EQ(s.robot.A.rows(), 0);
  EXPECT_EQ(s.robot.A.cols(), 3);
  EXPECT_EQ(s.path.kind, PathKind::SetPoint);
  EXPECT_DOUBLE_EQ(s.path.target.y(), -0.5);
  EXPECT_DOUBLE_EQ(s.sim.duration, 10.0);
  EXPECT_DOUBLE_EQ(s.sim.tolerance, SimParams{}.tolerance);
}

TEST(ScenarioLoader, IntegerAcceptedForFloat) {
  const Scenario s = load(replaced(replaced(kBase, "x = 1.0", "x = 1"), "rho = 5.0", "rho = 6"));
  EXPECT_DOUBLE_EQ(s.initial.x, 1.0);
  EXPECT_DOUBLE_EQ(s.controller.rho, 6.0);
}

TEST(ScenarioLoader, ConstraintsAndPaths) {
  const std::string constraints = "[constraints]\nA = [[0, 1, 1]]\nb = [2.5]\n\n";
  const Scenario c = load(replaced(kBase, kTarget, constraints + kTarget));
  ASSERT_EQ(c.robot.num_constraints(), 1);
  EXPECT_DOUBLE_EQ(c.robot.A(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(c.robot.b[0], 2.5);

  const std::string circle = "[path]\ntype = \"circle\"\ncenter = [1.0, 2.0]\nradius = 0.5\n\n";
  const Scenario p = load(replaced(kBase, kTarget, circle));
  EXPECT_EQ(p.path.kind, PathKind::Circle);
  EXPECT_DOUBLE_EQ(p.path.center.y(), 2.0);
  EXPECT_DOUBLE_EQ(p.path.speed, Path{}.speed);

  const std::string polyline = "[path]\ntype = \"polyline\"\npoints = [[0, 0], [1, 0]]\nloop = true\nspeed = 0.3\n\n";
  const Scenario l = load(replaced(kBase, kTarget, polyline));
  EXPECT_EQ(l.path.kind, PathKind::Polyline);
  EXPECT_TRUE(l.path.loop);
  EXPECT_DOUBLE_EQ(l.path.total_length(), 2.0);  // closed: there and back
}

// Without parent or [ee] a file is a chain, kinematics on the chain's path;
// dual_arm's parents, tips and weights come out as its file says.
TEST(ScenarioLoader, TreesFromParentAndEeTips) {
  const Scenario chain = load_scenario_arg("paper_3r");
  EXPECT_FALSE(chain.robot.tree.active);
  EXPECT_EQ(chain.robot.parent[1], 0);
  EXPECT_EQ(chain.robot.parent[2], 1);
  EXPECT_EQ(chain.robot.ee_tips, 0u);

  const Scenario dual = load_scenario_arg("dual_arm");
  const Robot& r = dual.robot;
  EXPECT_TRUE(r.tree.active);
  const std::vector<int> parents(r.parent.begin(), r.parent.begin() + r.n);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 1, 0, 3}));
  EXPECT_EQ(r.ee_tips, (1u << 2) | (1u << 4));
  EXPECT_EQ(r.tree.tip[2], 0.5);
  EXPECT_EQ(r.tree.tip[4], 0.5);
  EXPECT_EQ(r.tree.tip[1], 0.0);
  EXPECT_EQ(r.tree.subtree[0], 1.0);  // the torso carries both hands
  EXPECT_EQ(r.tree.subtree[1], 0.5);  // a shoulder, one
  // The right arm moved onto the left upper arm's end and the op point on
  // its hand alone: all the weight there, none below the left elbow.
  const Scenario one = load_scenario_arg("dual_arm", {{"joints.4.parent", "2"}, {"ee.tips", "[5]"}});
  EXPECT_EQ(one.robot.tree.tip[4], 1.0);
  EXPECT_EQ(one.robot.tree.subtree[1], 1.0);
  EXPECT_EQ(one.robot.tree.subtree[2], 0.0);
}

TEST(ScenarioLoader, ControllerJointRatesAsArray) {
  const Scenario s = load(replaced(kBase, "rho = 5.0", "rho = 5.0\nu_q_max = [1.0, 1.5, 3.0]"));
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[0], 1.0);
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[1], 1.5);
  EXPECT_DOUBLE_EQ(s.controller.u_q_max[2], 0.5);  // the joint's own setting
  // Its elements are named as the joints are, from 1: .2 is q2's rate.
  const Scenario two =
      load(replaced(kBase, "rho = 5.0", "rho = 5.0\nu_q_max = [1.0, 1.5, 3.0]"), {"controller.u_q_max.2=2.5"});
  EXPECT_DOUBLE_EQ(two.controller.u_q_max[0], 1.0);
  EXPECT_DOUBLE_EQ(two.controller.u_q_max[1], 2.5);
}

TEST(ScenarioLoader, PropsWallsAndBody) {
  const std::string world = kTarget +
                            "[[props]]\nshape = \"disc\"\nradius = 0.2\nx = 1.0\ny = -1.0\n"
                            "density = 0.5\n\n[[props]]\nsize = [0.4, 0.2]\nx = 0.0\ny = 2.0\n"
                            "angle = 0.3\n\n[[walls]]\nfrom = [-2, 0]\nto = [-2, 3]\n\n"
                            "[[walls]]\nshape = \"box\"\nx = 3.0\ny = 0.0\nsize = [0.2, 4.0]\n\n";
  const Scenario s = load(replaced(kBase, kTarget, world));
  ASSERT_EQ(s.world.props.size(), 2u);
  EXPECT_EQ(s.world.props[0].shape, PropShape::Disc);
  EXPECT_DOUBLE_EQ(s.world.props[0].radius, 0.2);
  EXPECT_DOUBLE_EQ(s.world.props[0].density, 0.5);
  EXPECT_EQ(s.world.props[1].shape, PropShape::Box);
  EXPECT_DOUBLE_EQ(s.world.props[1].size.x(), 0.4);
  EXPECT_DOUBLE_EQ(s.world.props[1].angle, 0.3);
  ASSERT_EQ(s.world.walls.size(), 2u);
  EXPECT_EQ(s.world.walls[0].shape, WallShape::Segment);
  EXPECT_DOUBLE_EQ(s.world.walls[0].to.y(), 3.0);
  EXPECT_EQ(s.world.walls[1].shape, WallShape::Box);
  EXPECT_DOUBLE_EQ(s.world.walls[1].size.y(), 4.0);
  const Scenario plain = load(kBase);
  EXPECT_TRUE(plain.world.props.empty());
  EXPECT_DOUBLE_EQ(plain.body.link_width, BodySpec{}.link_width);
}

// ---- Malformed inputs: each a one-place change of the base text ----

struct BadCase {
  std::string name;
  std::string from, to;  // the change
  std::string key;       // InputError::key(), quoted in the message when not empty
  std::string line_of;   // text whose line the message must name; "" for none
  std::string also;      // further text the message must contain
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

class BadScenario : public testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRejectedNamingKeyAndLine) {
  const BadCase& c = GetParam();
  const std::string text = replaced(kBase, c.from, c.to);
  try {
    load(text);
    FAIL() << "loaded without error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.key(), c.key) << message;
    if (!c.key.empty()) {
      EXPECT_NE(message.find("'" + c.key + "'"), std::string::npos) << message;
    }
    const std::string where =
        c.line_of.empty() ? kSource + ": " : kSource + ":" + std::to_string(line_of(text, c.line_of)) + ": ";
    EXPECT_EQ(message.rfind(where, 0), 0u) << message << "\n  expected to start with " << where;
    EXPECT_NE(message.find(c.also), std::string::npos) << message << "\n  expected: " << c.also;
  }
}

const std::string kConstraintsHead = "[constraints]\n";
const std::string kCircleHead = "[path]\ntype = \"circle\"\n";

const BadCase kBadCases[] = {
    {"syntax_error", "rho = 5.0", "rho = = 5.0", "", "rho = = 5.0", "TOML syntax error"},
    {"unknown_key", "rho = 5.0", "rho_swich = 4.0", "controller.rho_swich", "rho_swich",
     "unknown key 'controller.rho_swich'; did you mean 'rho_switch'?"},
    {"unknown_table", "[sim]", "[simulation]", "simulation", "[simulation]", "unknown key"},
    {"platform_not_a_table", "[platform]\nx = 1.0\ny = 2.0\ntheta = 0.5\njoint_offset = 0.1\n", "platform = 3\n",
     "platform", "platform = 3", "expected a table"},
    {"string_for_number", "rho = 5.0", "rho = \"five\"", "controller.rho", "rho =", "= \"five\": expected a number"},
    {"number_for_bool", "platform_assist = false", "platform_assist = 1", "controller.platform_assist",
     "platform_assist", "expected true or false"},
    {"number_for_string", "name = \"loader test\"", "name = 5", "name", "name = 5", "expected a string"},
    {"nan", "rho = 5.0", "rho = nan", "controller.rho", "rho = nan", "finite"},
    {"inf", "duration = 10.0", "duration = inf", "sim.duration", "duration", "finite"},
    {"dt_zero", "dt = 0.001", "dt = 0.0", "sim.dt", "dt = 0.0", "must be > 0"},
    {"negative_duration", "duration = 10.0", "duration = -1.0", "sim.duration", "duration", "must be > 0"},
    {"negative_gain", "rho = 5.0", "rho = 5.0\nk_m = -1", "controller.k_m", "k_m", "must be > 0"},
    {"min_above_max", "min = -2.0", "min = 2.5", "joints.2.min", "min = 2.5", "< max = 2"},
    {"q0_outside_limits", "q0 = 0.5", "q0 = 2.5", "joints.2.q0", "q0 = 2.5", "outside [min, max] = [-2, 2] of joint 2"},
    {"q_star_outside_limits", "q_star = 0.4", "q_star = -3.0", "joints.2.q_star", "q_star", "outside"},
    {"prismatic_first_joint", "type = \"revolute\"\nlength = 0.7", "type = \"prismatic\"\nlength = 0.7",
     "joints.1.type", "type = \"prismatic\"\nlength = 0.7", "must be revolute"},
    {"limits_on_joint_1", "length = 0.7", "length = 0.7\nmax = 1.0", "joints.1.max", "max = 1.0",
     "q1 is unconstrained"},
    {"prismatic_without_limits", "max = 1.2\n", "", "joints.3.max", "[[joints]]\ntype = \"prismatic\"",
     "needs both min and max"},
    {"joint_without_type", "type = \"revolute\"\nlength = 0.5", "length = 0.5", "joints.2.type",
     "[[joints]]\nlength = 0.5", "missing"},
    {"unknown_joint_type", "type = \"prismatic\"", "type = \"spherical\"", "joints.3.type", "spherical",
     "\"revolute\" or \"prismatic\""},
    {"negative_length", "length = 0.5", "length = -0.5", "joints.2.length", "length = -0.5", ">= 0"},
    {"unknown_joint_key", "length = 0.5", "lenght = 0.5", "joints.2.lenght", "lenght", "did you mean 'length'?"},
    {"no_joints", kJoint0 + kJoint1 + kJoint2, "", "joints", "", "missing"},
    {"nine_joints", kJoint2,
     kJoint2 + kExtraJoint + kExtraJoint + kExtraJoint + kExtraJoint + kExtraJoint + kExtraJoint, "joints", "",
     "9 joints given, at most 8 are supported"},
    {"constraints_row_length", kTarget, kConstraintsHead + "A = [[0.0, 1.0]]\nb = [1.0]\n\n" + kTarget,
     "constraints.A.0", "A =", "expected one per joint (n = 3)"},
    {"constraints_b_count", kTarget, kConstraintsHead + "A = [[0.0, 1.0, 0.0]]\nb = [1.0, 2.0]\n\n" + kTarget,
     "constraints.b", "b =", "one per row of A"},
    {"constraints_first_column", kTarget, kConstraintsHead + "A = [[1.0, 1.0, 0.0]]\nb = [1.0]\n\n" + kTarget,
     "constraints.A.0.0", "A =", "q1 is unconstrained"},
    {"constraints_zero_row", kTarget, kConstraintsHead + "A = [[0.0, 0.0, 0.0]]\nb = [1.0]\n\n" + kTarget,
     "constraints.A.0", "A =", "non-zero norm"},
    {"target_and_path", kTarget, kTarget + kCircleHead + "center = [0.0, 0.0]\nradius = 1.0\n\n", "path", "[path]",
     "not both"},
    {"circle_radius_zero", kTarget, kCircleHead + "center = [0.0, 0.0]\nradius = 0.0\n\n", "path.radius", "radius",
     "must be > 0"},
    {"circle_without_center", kTarget, kCircleHead + "radius = 1.0\n\n", "path.center", "[path]", "missing"},
    {"polyline_one_point", kTarget, "[path]\ntype = \"polyline\"\npoints = [[0.0, 0.0]]\n\n", "path.points", "points",
     "at least 2 points"},
    {"unknown_path_type", kTarget, "[path]\ntype = \"spiral\"\n\n", "path.type", "spiral", "unknown path type"},
    {"key_of_other_path_type", kTarget, "[path]\ntype = \"polyline\"\npoints = [[0, 0], [1, 0]]\nradius = 1.0\n\n",
     "path.radius", "radius", "for a polyline path"},
    {"joint_rates_count", "rho = 5.0", "rho = 5.0\nu_q_max = [1.0, 2.0]", "controller.u_q_max", "u_q_max = [1.0",
     "n = 3"},
    {"prop_unknown_shape", kTarget, kTarget + "[[props]]\nshape = \"cone\"\nx = 1.0\ny = 1.0\n\n", "props.0.shape",
     "cone", "\"box\" or \"disc\""},
    {"prop_without_position", kTarget, kTarget + "[[props]]\nshape = \"disc\"\nradius = 0.2\n\n", "props.0.x",
     "[[props]]", "missing"},
    {"prop_negative_size", kTarget, kTarget + "[[props]]\nsize = [0.2, -0.1]\nx = 1.0\ny = 1.0\n\n", "props.0.size",
     "size =", "must be > 0"},
    {"prop_unknown_key", kTarget, kTarget + "[[props]]\nx = 1.0\ny = 1.0\nmass = 3.0\n\n", "props.0.mass", "mass",
     "unknown key"},
    {"wall_degenerate_segment", kTarget, kTarget + "[[walls]]\nfrom = [1.0, 1.0]\nto = [1.0, 1.0]\n\n", "walls.0.to",
     "to =", "distinct"},
    {"path_faster_than_ee", kTarget, kCircleHead + "center = [0.0, 0.0]\nradius = 1.0\nspeed = 5.0\n\n", "path.speed",
     "speed = 5.0", "must be < controller.v_e_max"},
    {"circle_tiny_radius", kTarget, kCircleHead + "center = [0.0, 0.0]\nradius = 1e-9\n\n", "path.radius", "radius",
     "must be >= 0.001 m"},
    {"polyline_identical_points", kTarget, "[path]\ntype = \"polyline\"\npoints = [[1, 1], [1, 1], [1, 1]]\n\n",
     "path.points", "points", "all the same"},
    {"run_too_long", "duration = 10.0", "duration = 1e300", "sim.duration", "[sim]", "at most"},
    {"body_zero_width", "joint_offset = 0.1", "joint_offset = 0.1\nwidth = 0.0", "platform.width", "width = 0.0",
     "must be > 0"},
    // A rule broken by a default: there is no value to point at, so the
    // message says the key was not given (a fuzz find: it crashed before).
    {"push_default_speed_too_fast", kTarget + kTail,
     kTarget + "[[props]]\nname = \"box\"\nx = 1.0\ny = 1.0\n\n[push]\nprop = \"box\"\ngoal = [0.5, 1.0]\n\n" +
         replaced(kTail, "rho = 5.0", "rho = 5.0\nv_e_max = 0.2"),
     "push.target_speed", "[push]", "not given, so its default is in force: must be < controller.v_e_max = 0.2"},
};

INSTANTIATE_TEST_SUITE_P(Malformed, BadScenario, testing::ValuesIn(kBadCases),
                         [](const testing::TestParamInfo<BadCase>& info) { return info.param.name; });

// ---- Overrides ----

TEST(ScenarioOverrides, ParseSplitsAtFirstEquals) {
  const Override o = parse_override("path.type=\"a=b\"");
  EXPECT_EQ(o.key, "path.type");
  EXPECT_EQ(o.value, "\"a=b\"");
}

TEST(ScenarioOverrides, MalformedArgumentsAreRejected) {
  for (const std::string arg : {"controller.rho", "=6", "controller.rho="}) {
    try {
      parse_override(arg);
      ADD_FAILURE() << arg << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--set " + arg), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioOverrides, ChangeValues) {
  const Scenario s = load(kBase, {"controller.rho=6", "joints.2.min=-1.5", "sim.tolerance=0.01"});
  EXPECT_DOUBLE_EQ(s.controller.rho, 6.0);
  EXPECT_DOUBLE_EQ(s.robot.joints[1].min, -1.5);
  EXPECT_DOUBLE_EQ(s.sim.tolerance, 0.01);
}

TEST(ScenarioOverrides, CreateMissingTables) {
  const std::string no_target = replaced(kBase, kTarget, "");
  const Scenario s = load(no_target, {"path.type=\"circle\"", "path.center=[1, 2]", "path.radius=0.5"});
  EXPECT_EQ(s.path.kind, PathKind::Circle);
  EXPECT_DOUBLE_EQ(s.path.center.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.path.radius, 0.5);
  // A bare word is taken as a string.
  EXPECT_EQ(load(no_target, {"path.type=circle", "path.center=[1, 2]", "path.radius=0.5"}).path.kind, PathKind::Circle);
}

TEST(ScenarioOverrides, ErrorsNameTheArgument) {
  struct Case {
    std::string set, key, also;
  };
  const Case cases[] = {
      {"controller.rho_swich=4", "controller.rho_swich", "did you mean 'rho_switch'?"},
      {"controller.rho=abc", "controller.rho", "= \"abc\": expected a number"},
      {"controller.rho=[1,", "controller.rho", "not a TOML value"},
      {"sim.dt=-1", "sim.dt", "= -1: must be > 0"},
      {"joints.6.min=-1", "joints.6.min", "index 6 is out of range: 'joints' has 3 entries (joints.1 to joints.3)"},
      {"joints.0.min=-1", "joints.0.min", "the first joint is 'joints.1' (3 joints: joints.1 to joints.3)"},
      {"joints.2.min=3", "joints.2.min", "< max = 2"},
      {"controller.u_q_max=[1,2,-3]", "controller.u_q_max.3", "= -3: must be > 0"},
      {"controller.rho.x=1", "controller.rho.x", "is a value"},
  };
  for (const Case& c : cases) {
    try {
      load(kBase, {c.set});
      ADD_FAILURE() << c.set << " was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("--set " + c.set + ": ", 0), 0u) << message;
      EXPECT_EQ(e.key(), c.key) << message;
      EXPECT_NE(message.find(c.also), std::string::npos) << message << "\n  expected: " << c.also;
    }
  }
}

}  // namespace
}  // namespace mm

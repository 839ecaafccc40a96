// Readers of the scenario file's sections, each filling its part of the
// Scenario and checking that section's rules. The loader calls them in the
// order below: later sections use what earlier ones found (n, q0).
#pragma once

#include <optional>
#include <vector>

#include "core/spec/scenario.hpp"
#include "core/io/toml_reader.hpp"

namespace mm::scenario_io {

// Per-joint u_q_max overrides from [[joints]], applied over [controller]'s.
using JointRateLimits = std::vector<std::optional<double>>;

void read_platform(const TableReader& root, Scenario& out);
// Robot joints, initial.q and controller.q_star.
JointRateLimits read_joints(const TableReader& root, Scenario& out);
void read_constraints(const TableReader& root, Scenario& out);
// [ee] tips -> robot.ee_tips (after the joints: it needs the tree).
void read_ee(const TableReader& root, Scenario& out);
// [target] or [path] -> out.path, prepared.
void read_reference(const TableReader& root, Scenario& out);
void read_controller(const TableReader& root, const JointRateLimits& joint_limits, Scenario& out);
void read_sim(const TableReader& root, Scenario& out);
// [[props]] and [[walls]] -> out.world (the body outline is read with the
// platform and the joints).
void read_world(const TableReader& root, Scenario& out);
// [push], after [[props]] (it names one of them) and the reference.
void read_push(const TableReader& root, Scenario& out);

}  // namespace mm::scenario_io

#include "core/study/sweep_spec.hpp"

#include <algorithm>
#include <cstdio>

#include "core/control/conditions.hpp"
#include "core/util/input_error.hpp"
#include "core/io/run_loader.hpp"
#include "core/io/scenario_writer.hpp"

namespace mm::study {

namespace {

std::vector<Override> with_vary(const SweepSpec& spec, const std::vector<double>& values) {
  std::vector<Override> all = spec.sets;
  for (Override& o : vary_overrides(spec.varies, values)) all.push_back(std::move(o));
  return all;
}

// 64-bit FNV-1a: a stable content hash, the same on every machine.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace

RunSpec load_sweep_base(const SweepSpec& spec) {
  for (const Override& o : spec.sets) {
    if (is_drawn_key(o.key)) {
      throw InputError(o.key, "--set " + o.key + "=" + o.value +
                                  ": the sweep draws the initial joints, heading and target (in a transport, "
                                  "each robot's joints, heading and platform) itself, so this key would be ignored");
    }
  }
  RunSpec base = load_run_arg(spec.scenario_arg, spec.sets, LoadFor::Sweep);
  if (base.world.push.enabled) {
    throw InputError("push", base.source +
                                 ": [push]: a sweep draws each sample's target and runs without the "
                                 "Box2D world, while [push] moves the target from the world; sweep a scenario "
                                 "without [push]");
  }
  for (std::size_t r = 0; r < base.robots.size(); ++r) {
    const Robot& robot = base.robots[r].robot;
    // A transport's keys are robots.R.KEY (core/io/coop_loader.hpp).
    const std::string prefix = base.cooperative() ? "robots." + std::to_string(r) + "." : "";
    const std::string of_robot = base.cooperative() ? " of robot " + std::to_string(r) : "";
    for (int i = 0; i < robot.n; ++i) {
      const Joint& j = robot.joints[i];
      const std::string name = "joint " + std::to_string(i + 1) + of_robot + " (" + prefix + joint_key(i) + ")";
      if (j.type == JointType::Prismatic && j.has_min() != j.has_max()) {
        throw InputError(prefix + joint_key(i),
                         name + ": a sweep draws a prismatic joint between its limits, so it needs both min and max");
      }
      if (j.has_min() && j.has_max() && !(j.max - j.min > 2 * spec.draw.margin)) {
        throw InputError("--margin", "--margin " + exact_number(spec.draw.margin) + ": " + name + " spans only " +
                                         exact_number(j.max - j.min) + "; the margin must be less than half its range");
      }
    }
  }
  if (!spec.varies.empty()) {
    std::vector<double> mid;
    for (const VaryRange& r : spec.varies) mid.push_back(0.5 * (r.lo + r.hi));
    try {
      (void)load_run_arg(spec.scenario_arg, with_vary(spec, mid), LoadFor::Sweep);
    } catch (const InputError& e) {
      std::string ranges;
      for (const VaryRange& r : spec.varies) ranges += " --vary " + r.text;
      throw InputError(e.key(), "at the midpoint of" + ranges + ": " + e.what());
    }
  }
  return base;
}

SampleSetup build_sample(const SweepSpec& spec, const RunSpec& base, long index) {
  SampleSetup out;
  out.index = index;
  out.vary_values = draw_vary(spec.varies, spec.seed, static_cast<std::uint64_t>(index));
  RunSpec run = base;
  if (!spec.varies.empty()) {
    try {
      run = load_run_arg(spec.scenario_arg, with_vary(spec, out.vary_values), LoadFor::Sweep);
    } catch (const InputError& e) {
      // The loader names the override "--set"; here it came from --vary.
      out.reason = e.what();
      for (const VaryRange& r : spec.varies) {
        const std::string as_set = "--set " + r.key + "=";
        if (out.reason.rfind(as_set, 0) == 0) out.reason.replace(0, 5, "--vary");
      }
      return out;
    }
  }
  const std::uint64_t i = static_cast<std::uint64_t>(index);
  const bool drawn = run.cooperative()
                         ? draw_grasping_starts(run, spec.seed, i, spec.draw)
                         : draw_initial(run.robots.front(), run.references.front(), spec.seed, i, spec.draw);
  if (!drawn) {
    out.reason = "no q in F with d(q, F^c) >= " + exact_number(spec.draw.margin) + " found in 10000 draws";
    return out;
  }
  // q0 is new: the conditions that involve it are checked again.
  for (std::size_t r = 0; r < run.robots.size(); ++r) {
    const RobotSpec& s = run.robots[r];
    const std::string prefix = run.cooperative() ? "robots." + std::to_string(r) + "." : "";
    for (const Condition& c : check_conditions(s.robot, s.controller, s.initial, run.sim.dt, run.sim.duration)) {
      if (c.ok || c.severity != Severity::Error) continue;
      out.reason = "key '" + prefix + c.key + "': " + c.rule + (c.detail.empty() ? "" : " (" + c.detail + ")");
      return out;
    }
  }
  if (!run.cooperative()) run.references.front().prepare();
  out.run = std::move(run);
  return out;
}

std::string sweep_identity(const SweepSpec& spec, const RunSpec& base) {
  char hash[17];
  const std::string text = run_to_toml(base);
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  // The hash, not the path: shards on other machines may keep the file elsewhere.
  // joint_keys=from_1: its --vary and --set keys count the joints from 1
  // (core/model/robot.hpp); a file written when they counted from 0 has no
  // such word, and so is refused by --resume and sweep-merge, not read with
  // every joint key shifted by one.
  std::string id = "# mmsim-headless sweep: joint_keys=from_1 scenario_hash=" + std::string(hash) +
                   " samples=" + std::to_string(spec.samples) + " seed=" + std::to_string(spec.seed) +
                   " duration=" + (spec.duration ? exact_number(*spec.duration) : std::string("scenario")) +
                   " margin=" + exact_number(spec.draw.margin) +
                   " target_radius=" + exact_number(spec.draw.target_radius);
  for (const VaryRange& r : spec.varies) id += " --vary " + r.text;
  for (const Override& o : spec.sets) id += " --set " + o.key + "=" + o.value;
  return id;
}

void check_step_count(const SweepSpec& spec, const RunSpec& base) {
  // The smallest dt and the longest duration any sample can draw.
  double dt = base.sim.dt, duration = spec.duration.value_or(base.sim.duration);
  for (const VaryRange& r : spec.varies) {
    if (r.key == "sim.dt" && !(r.lo > 0)) {
      throw InputError("--vary", "--vary " + r.text + ": sim.dt must be > 0 over the whole range (LO > 0)");
    }
    if (r.key == "sim.dt") dt = std::min(dt, r.lo);
    if (r.key == "sim.duration" && !spec.duration) duration = std::max(duration, r.hi);
  }
  if (duration / dt > 1e10) {
    throw InputError(spec.duration ? "--duration" : "sim.duration",
                     "a sample could run more than 1e10 steps (duration " + exact_number(duration) + " s at sim.dt " +
                         exact_number(dt) + " s); shorten it or raise sim.dt");
  }
}

IndexRange shard_range(long samples, long shard, long count) {
  // The first samples % count shards hold one row more than the others.
  const long q = samples / count, r = samples % count;
  const auto at = [&](long k) { return q * k + std::min(k, r); };
  return {at(shard), at(shard + 1)};
}

}  // namespace mm::study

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

CompareSpec parse_compare(const std::string& text) {
  const auto fail = [&](const std::string& rule) {
    throw InputError("--compare", "option '--compare " + text + "': " + rule);
  };
  CompareSpec c;
  c.text = text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) fail("expected KEY=V1,V2[,...], e.g. controller.rho_switch=3.5,4.5");
  c.key = text.substr(0, eq);
  // Values split at commas outside brackets and quotes: [1, 2] is one.
  std::string value;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = eq + 1; i <= text.size(); ++i) {
    const char ch = i < text.size() ? text[i] : ',';
    if (ch == '"') quoted = !quoted;
    if (!quoted && (ch == '[' || ch == '{')) ++depth;
    if (!quoted && (ch == ']' || ch == '}')) --depth;
    if (ch == ',' && depth == 0 && !quoted) {
      if (value.empty()) fail("a value is empty");
      c.values.push_back(value);
      value.clear();
    } else {
      value += ch;
    }
  }
  if (c.values.size() < 2) fail("give at least two values, separated by commas");
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (c.values[i] == c.values[j]) fail("the value " + c.values[i] + " is given twice");
    }
  }
  if (is_drawn_key(c.key)) fail("the sweep draws the initial state and target itself; compare another key");
  return c;
}

long row_count(const SweepSpec& spec) {
  return spec.samples * (spec.compare ? static_cast<long>(spec.compare->values.size()) : 1L);
}

namespace {

// The spec under --compare value j: the value as one more --set, and no
// --compare left.
SweepSpec with_compare_value(const SweepSpec& spec, std::size_t j) {
  SweepSpec one = spec;
  one.compare.reset();
  one.sets.push_back({spec.compare->key, spec.compare->values[j]});
  return one;
}

RunSpec load_one_base(const SweepSpec& spec);

// Why run, with the start drawn in `drawn` put in, cannot start: a joint
// outside its limits or A q > b; "" when it can. Each robot takes its drawn
// q0, heading and platform, and one robot its drawn target (a transport
// keeps its own object path: the compared value may be one of its keys).
std::string take_start(RunSpec& run, const RunSpec& drawn) {
  for (std::size_t r = 0; r < run.robots.size(); ++r) {
    RobotSpec& s = run.robots[r];
    s.initial = drawn.robots[r].initial;
    if (!run.cooperative()) run.references[r] = drawn.references[r];
    const std::string prefix = run.cooperative() ? "robots." + std::to_string(r) + "." : "";
    for (int i = 0; i < s.robot.n; ++i) {
      const Joint& j = s.robot.joints[i];
      const double q = s.initial.q[i];
      if (q < j.min || q > j.max) {
        return "key '" + prefix + joint_key(i) + "': the drawn q" + std::to_string(i + 1) + " = " + exact_number(q) +
               " is outside [min, max] = [" + exact_number(j.min) + ", " + exact_number(j.max) + "]";
      }
    }
    for (int k = 0; k < s.robot.num_constraints(); ++k) {
      if (s.robot.A.row(k).dot(s.initial.q) > s.robot.b[k]) {
        return "key '" + prefix + "constraints.A': the drawn q breaks row " + std::to_string(k) + " of A q <= b";
      }
    }
  }
  return "";
}

// q0 is new: the conditions that involve it are checked again. The first
// error's words, or "" (the reference then made ready to run).
std::string q0_refusal(RunSpec& run) {
  for (std::size_t r = 0; r < run.robots.size(); ++r) {
    const RobotSpec& s = run.robots[r];
    const std::string prefix = run.cooperative() ? "robots." + std::to_string(r) + "." : "";
    for (const Condition& c : check_conditions(s.robot, s.controller, s.initial, run.sim.dt, run.sim.duration)) {
      if (c.ok || c.severity != Severity::Error) continue;
      return "key '" + prefix + c.key + "': " + c.rule + (c.detail.empty() ? "" : " (" + c.detail + ")");
    }
  }
  if (!run.cooperative()) run.references.front().prepare();
  return "";
}

}  // namespace

RunSpec load_sweep_base(const SweepSpec& spec) {
  if (!spec.compare) return load_one_base(spec);
  for (const VaryRange& v : spec.varies) {
    if (v.key == spec.compare->key) {
      throw InputError("--compare", "option '--compare " + spec.compare->text + "': " + v.key +
                                        " is also varied (--vary " + v.text + "); compare or vary it, not both");
    }
  }
  for (const Override& o : spec.sets) {
    if (o.key == spec.compare->key) {
      throw InputError("--compare", "option '--compare " + spec.compare->text + "': " + o.key + " is also set (--set " +
                                        o.key + "=" + o.value + "); leave out one");
    }
  }
  std::optional<RunSpec> first;
  for (std::size_t j = 0; j < spec.compare->values.size(); ++j) {
    try {
      RunSpec base = load_one_base(with_compare_value(spec, j));
      if (!first) first = std::move(base);
    } catch (const InputError& e) {
      std::string why = e.what();
      const std::string as_set = "--set " + spec.compare->key + "=";
      if (why.rfind(as_set, 0) == 0) why.replace(0, 5, "--compare");
      throw InputError(e.key(), "option '--compare " + spec.compare->text + "': " + why);
    }
  }
  return std::move(*first);
}

namespace {

RunSpec load_one_base(const SweepSpec& spec) {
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

SampleSetup build_one_sample(const SweepSpec& spec, const RunSpec& base, long index);

}  // namespace

SampleSetup build_sample(const SweepSpec& spec, const RunSpec& base, long index) {
  if (!spec.compare) return build_one_sample(spec, base, index);
  const long values = static_cast<long>(spec.compare->values.size());
  const long sample = index / values;
  const std::size_t j = static_cast<std::size_t>(index % values);
  // The start, drawn once: under the first value.
  SampleSetup drawn = build_one_sample(with_compare_value(spec, 0), base, sample);
  SampleSetup out;
  out.index = index;
  out.sample = sample;
  out.compare_value = spec.compare->values[j];
  out.vary_values = drawn.vary_values;
  if (!drawn.run) {
    out.reason = drawn.reason;
    return out;
  }
  if (j == 0) {
    out.run = std::move(drawn.run);
    return out;
  }
  const SweepSpec mine = with_compare_value(spec, j);
  RunSpec run;
  try {
    run = load_run_arg(mine.scenario_arg, with_vary(mine, out.vary_values), LoadFor::Sweep);
  } catch (const InputError& e) {
    out.reason = e.what();
    return out;
  }
  out.reason = take_start(run, *drawn.run);
  if (out.reason.empty()) out.reason = q0_refusal(run);
  if (!out.reason.empty()) {
    out.reason += " (" + spec.compare->key + " = " + out.compare_value + ", the start drawn under " +
                  spec.compare->values[0] + ")";
    return out;
  }
  out.run = std::move(run);
  return out;
}

namespace {

SampleSetup build_one_sample(const SweepSpec& spec, const RunSpec& base, long index) {
  SampleSetup out;
  out.index = index;
  out.sample = index;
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
  out.reason = q0_refusal(run);
  if (!out.reason.empty()) return out;
  out.run = std::move(run);
  return out;
}

}  // namespace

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
  // rows=: --compare runs each sample once per value (sweep-merge counts them).
  if (spec.compare) id += " rows=" + std::to_string(row_count(spec)) + " --compare " + spec.compare->text;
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

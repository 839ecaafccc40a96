// mmsim.Scenario: load(), parameters read from the parameter table
// (core/spec/param_table.hpp) and written through the loader as --set.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "core/io/closest_key.hpp"
#include "core/io/run_loader.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/spec/param_table.hpp"
#include "core/util/input_error.hpp"
#include "core/util/number_text.hpp"

namespace mm::py {

PyScenario load_scenario(const std::string& arg, const std::vector<Override>& overrides) {
  return PyScenario{arg, overrides, load_run_arg(arg, overrides)};
}

std::string toml_value_text(const pyb::handle& value) {
  // A str is taken as --set takes its VALUE: TOML text, or a bare word.
  if (pyb::isinstance<pyb::str>(value)) return value.cast<std::string>();
  if (pyb::isinstance<pyb::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (pyb::isinstance<pyb::int_>(value)) return pyb::str(value).cast<std::string>();
  // numpy scalars and arrays, lists and tuples
  if (pyb::hasattr(value, "tolist") && !pyb::isinstance<pyb::float_>(value))
    return toml_value_text(value.attr("tolist")());
  if (pyb::isinstance<pyb::list>(value) || pyb::isinstance<pyb::tuple>(value)) {
    std::string text = "[";
    bool first = true;
    for (const pyb::handle item : value) {
      if (!first) text += ", ";
      first = false;
      text += toml_value_text(item);
    }
    return text + "]";
  }
  if (pyb::isinstance<pyb::float_>(value) || pyb::hasattr(value, "__float__")) {
    return number_text(value.cast<double>(), NumberStyle::TomlFloat);
  }
  throw pyb::type_error("cannot write a " + std::string(pyb::str(value.get_type().attr("__name__"))) +
                        " as a scenario value (a number, bool, str or a list of them)");
}

namespace {

std::vector<Override> with_override(const std::vector<Override>& overrides, const Override& o) {
  // A key set again replaces its earlier value, in place.
  std::vector<Override> out = overrides;
  for (Override& existing : out) {
    if (existing.key == o.key) {
      existing.value = o.value;
      return out;
    }
  }
  out.push_back(o);
  return out;
}

std::vector<Override> overrides_from(const pyb::object& sets) {
  std::vector<Override> out;
  if (sets.is_none()) return out;
  for (const auto& item : pyb::dict(sets)) {
    out = with_override(out, Override{pyb::str(item.first).cast<std::string>(), toml_value_text(item.second)});
  }
  return out;
}

const ParamInfo& param_or_throw(const std::string& key) {
  if (const ParamInfo* p = find_param(key)) return *p;
  std::vector<std::string> keys;
  for (const ParamInfo& p : param_table()) keys.push_back(p.key());
  std::vector<std::string_view> views(keys.begin(), keys.end());
  const std::optional<std::string> near = closest_key(key, views);
  throw pyb::key_error("no parameter '" + key + "' in the parameter table" +
                       (near ? " (did you mean '" + *near + "'?)" : std::string()) +
                       "; other keys can be written with Scenario.set(key, value), as --set does");
}

// The robot a key reads: "robots.I.controller.X" is robot I's in a
// cooperative scenario (as --set spells it); a bare controller key is the
// one robot's. strips the prefix from key.
std::size_t robot_of(const PyScenario& s, std::string& key) {
  const std::string prefix = "robots.";
  if (key.rfind(prefix, 0) != 0) {
    if (s.spec.cooperative() && key.rfind("controller.", 0) == 0) {
      throw pyb::key_error("'" + key + "': a cooperative scenario has one controller per robot; read robots.I." + key +
                           " (I from 0 to " + std::to_string(s.spec.num_robots() - 1) +
                           "), or scenario.robots[I].controller");
    }
    return 0;
  }
  const std::size_t dot = key.find('.', prefix.size());
  const std::string index =
      key.substr(prefix.size(), dot == std::string::npos ? std::string::npos : dot - prefix.size());
  const bool digits = !index.empty() && index.size() < 4 && index.find_first_not_of("0123456789") == std::string::npos;
  if (!s.spec.cooperative() || !digits || dot == std::string::npos ||
      std::stoul(index) >= static_cast<std::size_t>(s.spec.num_robots())) {
    throw pyb::key_error("'" + key + "': robots.I. keys name a robot of a cooperative scenario, I from 0 to " +
                         std::to_string(s.spec.num_robots() - 1) +
                         (s.spec.cooperative() ? std::string() : "; this scenario has one robot: drop the prefix"));
  }
  key = key.substr(dot + 1);
  return std::stoul(index);
}

pyb::object param_value(const PyScenario& s, std::string key) {
  const std::size_t robot = robot_of(s, key);
  const ParamInfo& p = param_or_throw(key);
  const RobotSpec& first = s.spec.robots[robot];
  switch (p.type) {
    case ParamType::Flag:
      return pyb::bool_(first.controller.*(p.controller_flag));
    case ParamType::JointNumbers: {
      const VecQ& v = first.controller.*(p.joint_numbers);
      pyb::array_t<double> out(v.size());
      for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = v[i];
      return out;
    }
    case ParamType::Number:
      break;
  }
  return pyb::float_(p.value(first.controller, s.spec.sim));
}

}  // namespace

void bind_scenario(pyb::module_& m) {
  pyb::class_<PyScenario>(m, "Scenario", "A loaded scenario (mmsim.load); see docs/python.md.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.spec.name; })
      .def_property_readonly("source", [](const PyScenario& s) { return s.spec.source; })
      .def_property_readonly("arg", [](const PyScenario& s) { return s.arg; })
      .def_property_readonly("num_robots", [](const PyScenario& s) { return s.spec.num_robots(); })
      .def_property_readonly("cooperative", [](const PyScenario& s) { return s.spec.cooperative(); })
      .def_property_readonly("n_joints", [](const PyScenario& s) { return s.spec.robots.front().robot.n; })
      .def_property_readonly("warnings", [](const PyScenario& s) { return s.spec.warnings; })
      .def_property_readonly("overrides",
                             [](const PyScenario& s) {
                               pyb::dict d;
                               for (const Override& o : s.overrides) d[pyb::str(o.key)] = o.value;
                               return d;
                             })
      .def("get", &param_value, pyb::arg("key"), "A parameter's value by its key, e.g. 'controller.rho_switch'.")
      .def(
          "set",
          [](PyScenario& s, const std::string& key, const pyb::object& value) {
            const std::vector<Override> next = with_override(s.overrides, Override{key, toml_value_text(value)});
            RunSpec spec = load_run_arg(s.arg, next);  // InputError: the CLI's message; s unchanged
            s.overrides = next;
            s.spec = std::move(spec);
          },
          pyb::arg("key"), pyb::arg("value"),
          "Sets any scenario key as --set KEY=VALUE does, with the same rules and messages.")
      .def("copy", [](const PyScenario& s) { return PyScenario(s); });

  m.def(
      "_load", [](const std::string& arg, const pyb::object& sets) { return load_scenario(arg, overrides_from(sets)); },
      pyb::arg("name_or_path") = "", pyb::arg("set") = pyb::none());
  // mmsim.check: every load-time condition of each robot, as check prints it.
  m.def(
      "_check",
      [](const std::string& arg, const pyb::object& sets) {
        const RunSpec run = load_run_arg(arg, overrides_from(sets), LoadFor::Check);
        pyb::list out;
        for (std::size_t i = 0; i < run.robots.size(); ++i) {
          const RobotSpec& r = run.robots[i];
          const ConditionInputs in = condition_inputs(r, run.sim);
          const std::string prefix = run.cooperative() ? "robots." + std::to_string(i) + "." : "";
          for (const Condition& c : in.evaluate()) {
            pyb::dict d;
            d["robot"] = static_cast<int>(i);
            d["id"] = c.id;
            d["ok"] = c.ok;
            d["severity"] = c.severity == Severity::Error ? "error" : "warning";
            d["about"] = c.about;
            d["rule"] = c.rule;
            d["detail"] = c.detail;
            d["meaning"] = c.meaning;
            d["value"] = c.value;
            d["bound"] = c.bound;
            d["margin"] = c.margin;
            std::vector<std::string> keys = {prefix + c.key};
            for (const std::string& k : c.related) keys.push_back(prefix + k);
            d["keys"] = keys;
            pyb::list fixes;
            if (!c.ok && c.severity == Severity::Error) {
              for (const Fix& f : suggest_fixes(in, c)) {
                pyb::dict fd;
                fd["key"] = (f.key.rfind("sim.", 0) == 0 ? "" : prefix) + f.key;
                fd["from"] = f.flag ? pyb::object(pyb::bool_(f.from != 0.0)) : pyb::object(pyb::float_(f.from));
                fd["to"] = f.flag ? pyb::object(pyb::bool_(f.to != 0.0)) : pyb::object(pyb::float_(f.to));
                fd["text"] = fix_text(f, true, prefix);
                fixes.append(fd);
              }
            }
            d["fixes"] = fixes;
            out.append(d);
          }
        }
        return out;
      },
      pyb::arg("name_or_path") = "", pyb::arg("set") = pyb::none());
  // mmsim.fix: check --fix's plan, as --set values on top of the scenario's.
  m.def(
      "_fix",
      [](const std::string& arg, const pyb::object& sets) {
        const RunSpec run = load_run_arg(arg, overrides_from(sets), LoadFor::Check);
        if (run.robots.size() != 1) {
          throw InputError("", "fix takes a single-robot scenario; " + run.source + " has " +
                                   std::to_string(run.robots.size()) + " robots (check lists each one's fixes)");
        }
        const RobotSpec& r = run.robots.front();
        const FixPlan plan = plan_fix(condition_inputs(r, run.sim));
        std::vector<std::pair<std::string, std::string>> changes;
        for (const Fix& f : plan.changes) {
          changes.emplace_back(f.key, fix_value_text(f));
        }
        std::vector<std::string> elsewhere;
        for (const Fix& f : plan.elsewhere) elsewhere.push_back(fix_text(f, true));
        return pyb::make_tuple(plan.fixed, changes, elsewhere);
      },
      pyb::arg("name_or_path") = "", pyb::arg("set") = pyb::none());
  m.def("_toml_value", [](const pyb::object& v) { return toml_value_text(v); });
  m.def("_param_keys", [] {
    std::vector<std::tuple<std::string, std::string, std::string>> out;
    for (const ParamInfo& p : param_table()) {
      out.emplace_back(p.key(), std::string(p.unit), std::string(p.meaning));
    }
    return out;
  });
}

}  // namespace mm::py

// mmsim-headless check [SCENARIO] [--set KEY=VALUE]... [--fix OUT.toml]:
// every load-time condition (core/control/conditions.hpp) as a table, with
// the values that would pass a failed one (core/spec/condition_fixes.hpp);
// --fix writes the nearest accepted scenario. Exit 0 when the scenario is
// accepted (or fixed), 2 when it is not.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/io/scenario_writer.hpp"
#include "core/spec/condition_fixes.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/input_error.hpp"
#include "core/util/number_text.hpp"

namespace mm::headless {

namespace {

std::string num(double v) { return std::isnan(v) ? "-" : number_text(v, NumberStyle::Digits6); }

const char* status(const Condition& c) {
  if (c.ok) return "ok";
  return c.severity == Severity::Error ? "ERROR" : "warning";
}

// One robot's conditions; prefix "robots.0." in a cooperative run. Returns
// the number of failed errors.
int print_table(std::ostream& o, const ConditionInputs& in, const std::string& prefix) {
  int errors = 0;
  o << std::left << std::setw(9) << "status" << std::setw(17) << "rule" << std::setw(34) << "about" << std::setw(12)
    << "value" << std::setw(12) << "bound" << std::setw(12) << "margin"
    << "keys\n";
  for (const Condition& c : in.evaluate()) {
    std::string keys = prefix + c.key;
    for (const std::string& k : c.related) keys += ", " + prefix + k;
    o << std::setw(9) << status(c) << std::setw(17) << c.id << std::setw(34) << c.about << std::setw(12) << num(c.value)
      << std::setw(12) << num(c.bound) << std::setw(12) << num(c.margin) << keys << "\n";
    if (c.ok) continue;
    errors += c.severity == Severity::Error;
    o << "         " << c.rule << " (" << c.detail << ")\n         " << c.meaning << "\n";
    if (c.severity != Severity::Error) continue;
    const std::vector<Fix> fixes = suggest_fixes(in, c);
    if (fixes.empty()) o << "         no one key of the controller, q* or the limits fixes it alone\n";
    for (const Fix& f : fixes) o << "         passes alone: " << fix_text(f, true, prefix) << "\n";
  }
  return errors;
}

std::string set_line(const Fix& f) { return "--set " + f.key + "=" + fix_value_text(f); }

}  // namespace

int check_command(const std::vector<std::string>& args) {
  const Args a = parse_args(args, {"fix"}, {});
  const RunSpec run = load_run_arg(a.scenario, a.sets, LoadFor::Check);
  const std::string out = a.get("fix", "");
  if (!out.empty()) {
    if (run.robots.size() != 1) {
      throw InputError("--fix", "option '--fix " + out + "': takes a single-robot scenario; " + run.source + " has " +
                                    std::to_string(run.robots.size()) + " robots (check lists each one's fixes)");
    }
    // Writable before any work: a probe that is never committed leaves nothing.
    try {
      AtomicFile probe(out);
    } catch (const IoError& e) {
      throw IoError("option '--fix " + out + "': " + e.what());
    }
  }
  int errors = 0;
  std::vector<ConditionInputs> inputs;
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const RobotSpec& r = run.robots[i];
    inputs.push_back(condition_inputs(r, run.sim));
    const std::string prefix = run.cooperative() ? "robots." + std::to_string(i) + "." : "";
    if (run.robots.size() > 1) std::cout << "robot " << i << ":\n";
    errors += print_table(std::cout, inputs.back(), prefix);
  }
  std::cout << (errors == 0 ? "accepted" : "refused: " + std::to_string(errors) + " failed error(s)") << "\n";
  if (out.empty()) return errors == 0 ? 0 : 2;

  const FixPlan plan = plan_fix(inputs.front());
  if (!plan.fixed) {
    std::cerr << "mmsim-headless: check --fix: no change of the controller keys or q* alone makes " << run.source
              << " pass; nothing written to " << out << ".";
    if (!plan.elsewhere.empty()) {
      std::cerr << " Changes of q0, a limit or the geometry that would (each alone):";
      for (const Fix& f : plan.elsewhere) std::cerr << " " << fix_text(f, true);
    }
    std::cerr << "\n";
    return 2;
  }
  // The scenario as loaded, with the plan's controller and q*.
  Scenario fixed = load_scenario_arg(a.scenario, a.sets, LoadFor::Check);
  fixed.controller = plan.result.params;
  const std::string text = scenario_to_toml(fixed);
  (void)load_scenario_text(text, out);  // it must load as the file it is
  AtomicFile file(out);
  file.stream() << text;
  file.commit();
  std::cout << "wrote " << out << (plan.changes.empty() ? " (no change was needed)" : ", changed:") << "\n";
  for (const Fix& f : plan.changes) std::cout << set_line(f) << "\n";
  return 0;
}

}  // namespace mm::headless

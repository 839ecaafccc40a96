// The C++ side of the Python module (docs/python.md): the objects that the
// Python classes hold and the functions that register each part. A thin
// layer: every rule, law and number comes from the core, the world, the
// scene and the renderer, as the CLI uses them.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/spec/run_spec.hpp"
#include "scene/history.hpp"
#include "world/monitored_run.hpp"

namespace mm::py {

namespace pyb = pybind11;

// A loaded scenario: the CLI argument it came from, the --set overrides in
// force, and the run they give. Parameter writes load it again with one more
// override, so a write obeys exactly the rules of --set and fails with the
// CLI's message.
struct PyScenario {
  std::string arg;
  std::vector<Override> overrides;
  RunSpec spec;
};

PyScenario load_scenario(const std::string& arg, const std::vector<Override>& overrides);

// The value of a Python object as TOML value text, as --set takes it.
std::string toml_value_text(const pyb::handle& value);

// The trace's row layout as a numpy structured dtype: one float64 per
// number column and one 'U1' per mode letter, packed, in the trace's order.
struct TraceLayout {
  pyb::dtype dtype;
  std::size_t row_bytes = 0;
};
TraceLayout trace_layout(const RunSpec& spec);
// Appends the run's current row in that layout (row_bytes long).
void append_trace_row(const Run& run, std::size_t row_bytes, std::vector<unsigned char>& rows);
// rows (row_bytes each) as a structured array.
pyb::array trace_array(const TraceLayout& layout, const std::vector<unsigned char>& rows);

class PySimulation;

// The state an e law is called with: valid during the call only.
struct LawState {
  const EDesiredQuery* query = nullptr;
  const Simulation* robot = nullptr;  // the robot the law drives
  Kinematics full;                    // the whole kinematics at query->state, computed on demand
  bool full_valid = false;
  const EDesiredQuery& get() const;
};

// A Python e law bound to the robot it drives (core/control/e_law_hook.hpp):
// the callable, and the state object it is called with, made once.
class PyLaw {
 public:
  // e_law: a callable (t, state, ref) -> velocity; TypeError otherwise.
  explicit PyLaw(pyb::object e_law);
  ~PyLaw();
  PyLaw(const PyLaw&) = delete;
  PyLaw& operator=(const PyLaw&) = delete;
  // Makes robot's e law call this one's (the caller then resets the run, so
  // that the first mode is chosen with it). The robot must outlive the use.
  void drive(Simulation& robot);
  Vec2 call(const EDesiredQuery& q);

 private:
  pyb::object e_law_;
  // Shared with its Python object, which may outlive the law (it then
  // refuses every read).
  std::shared_ptr<LawState> state_ = std::make_shared<LawState>();
  pyb::object state_object_;
};

// ValueError unless spec has one robot: what (an e law) drives one.
void check_one_robot(const RunSpec& spec, const std::string& what);

// A run's trace rows and its JSON summary: `steps` steps of monitored, a
// row every `every` steps and the last (none without with_trace).
// Throws std::runtime_error when the state becomes non-finite.
std::pair<std::vector<unsigned char>, std::string> run_monitored(MonitoredRun& monitored, long steps, long every,
                                                                 bool with_trace, const TraceLayout& layout);

// One robot stepped as `run` steps it, with the history render() draws.
class PySimulation {
 public:
  PySimulation(const PyScenario& scenario, pyb::object e_law);
  ~PySimulation();
  PySimulation(const PySimulation&) = delete;
  PySimulation& operator=(const PySimulation&) = delete;

  void step(long n);
  void reset();
  void set_target(double x, double y);

  const RunSpec& spec() const { return spec_; }
  const MonitoredRun& monitored() const { return *run_; }
  const Simulation& sim() const { return run_->run().robot(0); }
  const std::vector<scene::History>& histories() const { return histories_; }
  bool has_law() const { return law_ != nullptr; }

 private:
  void check_usable() const;
  void record();
  RunSpec spec_;
  std::unique_ptr<MonitoredRun> run_;
  std::vector<scene::History> histories_;
  std::unique_ptr<PyLaw> law_;  // null: the built-in law
  std::string broken_;          // why the simulation must be reset, or ""
  bool in_call_ = false;        // a step() or reset() is running (an e law may not nest one)
};

void bind_scenario(pyb::module_& m);
void bind_run(pyb::module_& m);
void bind_simulation(pyb::module_& m);
void bind_render(pyb::module_& m);
void bind_sweep(pyb::module_& m);

}  // namespace mm::py

// mmsim.Simulation: one robot stepped as `run` steps it, its state as numpy
// arrays, and the user's e law (core/control/e_law_hook.hpp): a Python
// callable that gives the desired EE velocity, which the e law then bounds
// and solves as it does its own.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "core/sim/summary_format.hpp"
#include "core/util/number_text.hpp"

namespace mm::py {

namespace {

pyb::array_t<double> array_of(std::initializer_list<double> values) {
  pyb::array_t<double> out(static_cast<pyb::ssize_t>(values.size()));
  double* p = out.mutable_data();
  for (const double v : values) *p++ = v;
  return out;
}

pyb::array_t<double> array_of(const VecQ& v) {
  pyb::array_t<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_data()[i] = v[i];
  return out;
}

pyb::array_t<double> matrix_of(const Jac& J) {
  pyb::array_t<double> out({static_cast<pyb::ssize_t>(J.rows()), static_cast<pyb::ssize_t>(J.cols())});
  for (Eigen::Index r = 0; r < J.rows(); ++r) {
    for (Eigen::Index c = 0; c < J.cols(); ++c) out.mutable_at(r, c) = J(r, c);
  }
  return out;
}

std::string mode_text(Mode m) { return std::string(1, mode_char(m)); }

std::string time_text(double t) { return number_text(t, NumberStyle::Digits6); }

// The e law's return value as a velocity, or an exception that says what
// was wrong with it.
Vec2 to_velocity(const pyb::object& r, double t) {
  const auto fail = [&](const std::string& what) -> Vec2 {
    throw pyb::value_error("e_law returned " + std::string(pyb::repr(r)) + " at t = " + time_text(t) + " s: " + what +
                           "; it must return the desired EE velocity [m/s] as 2 finite numbers (a length-2 array)");
  };
  Vec2 v;
  if ((PyTuple_Check(r.ptr()) || PyList_Check(r.ptr())) && PySequence_Size(r.ptr()) == 2) {
    // The common case without numpy's conversion: two Python numbers.
    for (int i = 0; i < 2; ++i) {
      const pyb::object item = pyb::reinterpret_steal<pyb::object>(PySequence_GetItem(r.ptr(), i));
      const double x = PyFloat_AsDouble(item.ptr());
      if (x == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        return fail("element " + std::to_string(i) + " is not a number");
      }
      v[i] = x;
    }
  } else {
    pyb::array_t<double, pyb::array::forcecast> a = pyb::array_t<double, pyb::array::forcecast>::ensure(r);
    if (!a) {
      PyErr_Clear();
      return fail("not an array of numbers");
    }
    if (a.ndim() != 1 || a.size() != 2) {
      std::ostringstream shape;
      shape << "shape (";
      for (pyb::ssize_t d = 0; d < a.ndim(); ++d) shape << (d ? ", " : "") << a.shape(d);
      shape << (a.ndim() == 1 ? ",)" : ")");
      return fail(shape.str() + " instead of (2,)");
    }
    v = Vec2(a.at(0), a.at(1));
  }
  if (!v.allFinite()) return fail("not finite");
  return v;
}

Vec2 call_e_law(void* context, const EDesiredQuery& q) { return static_cast<PyLaw*>(context)->call(q); }

// Marks a step() or reset() as running for its scope.
struct InCall {
  bool& flag;
  explicit InCall(bool& f) : flag(f) { flag = true; }
  ~InCall() { flag = false; }
  InCall(const InCall&) = delete;
  InCall& operator=(const InCall&) = delete;
};

const char* kStateExpired =
    "the state passed to e_law is valid during the call only; keep copies of what you need (state.q, ...)";

}  // namespace

const EDesiredQuery& LawState::get() const {
  if (!query || !robot) throw std::runtime_error(kStateExpired);
  return *query;
}

PyLaw::PyLaw(pyb::object e_law) : e_law_(std::move(e_law)) {
  if (!PyCallable_Check(e_law_.ptr())) {
    throw pyb::type_error("e_law must be a callable (t, state, ref) -> desired EE velocity, or None");
  }
  state_object_ = pyb::cast(state_);
}

PyLaw::~PyLaw() {
  state_->robot = nullptr;
  state_->query = nullptr;
}

void PyLaw::drive(Simulation& robot) {
  state_->robot = &robot;
  robot.set_e_desired(EDesiredHook{&call_e_law, this});
}

Vec2 PyLaw::call(const EDesiredQuery& q) {
  state_->query = &q;
  state_->full_valid = false;
  struct Expire {
    LawState& s;
    ~Expire() { s.query = nullptr; }
  } expire{*state_};
  const pyb::object r = e_law_(q.t, state_object_, array_of({q.ref.p.x(), q.ref.p.y()}));
  return to_velocity(r, q.t);
}

void check_one_robot(const RunSpec& spec, const std::string& what) {
  if (spec.num_robots() != 1) {
    throw pyb::value_error(what + " runs one robot; " + spec.source + " has " + std::to_string(spec.num_robots()) +
                           " (mmsim.run and mmsim.render take any scenario without e_law)");
  }
}

PySimulation::PySimulation(const PyScenario& scenario, pyb::object e_law) : spec_(scenario.spec) {
  check_one_robot(spec_, "Simulation");
  if (!e_law.is_none()) law_ = std::make_unique<PyLaw>(std::move(e_law));
  run_ = std::make_unique<MonitoredRun>(spec_);
  histories_.emplace_back(spec_.sim.dt);
  if (law_) {
    law_->drive(run_->run().robot(0));
    reset();  // t = 0 again, the first mode chosen with the user's law
  } else {
    record();
  }
}

PySimulation::~PySimulation() = default;

void PySimulation::check_usable() const {
  if (!broken_.empty()) throw std::runtime_error(broken_ + "; call reset() to start again");
}

void PySimulation::record() {
  for (std::size_t i = 0; i < histories_.size(); ++i) histories_[i].record(run_->run().robot(static_cast<int>(i)));
}

void PySimulation::step(long n) {
  check_usable();
  // An e law that steps or resets its own simulation would nest its call.
  if (in_call_) throw std::runtime_error("step() was called while this simulation's step or reset was running");
  const InCall in_call(in_call_);
  if (n < 0) throw pyb::value_error("step(n): n = " + std::to_string(n) + ", expected n >= 0");
  const auto loop = [&] {
    for (long k = 0; k < n; ++k) {
      run_->step();
      record();
      if (!run_->run().finite()) {
        throw std::runtime_error("internal error: the state became non-finite at t = " + time_text(run_->run().time()) +
                                 " s");
      }
    }
  };
  try {
    if (!law_) {
      pyb::gil_scoped_release nogil;
      loop();
    } else {
      loop();
    }
  } catch (...) {
    broken_ = "the simulation stopped in the step from t = " + time_text(run_->run().time() - spec_.sim.dt) + " s";
    throw;
  }
}

void PySimulation::reset() {
  if (in_call_) throw std::runtime_error("reset() was called while this simulation's step or reset was running");
  const InCall in_call(in_call_);
  broken_.clear();
  try {
    run_->reset();
  } catch (...) {
    broken_ = "the simulation failed to reset";
    throw;
  }
  for (scene::History& h : histories_) h.clear();
  record();
}

void PySimulation::set_target(double x, double y) {
  check_usable();
  if (!std::isfinite(x) || !std::isfinite(y)) throw pyb::value_error("set_target: x and y must be finite [m]");
  run_->run().robot(0).set_target(Vec2(x, y));
}

void bind_simulation(pyb::module_& m) {
  pyb::class_<LawState, std::shared_ptr<LawState>>(
      m, "LawState", "The state an e law is called with (valid during the call): the attributes of a Simulation.")
      .def_property_readonly("t", [](const LawState& s) { return s.get().t; })
      .def_property_readonly("mode",
                             [](const LawState& s) {
                               s.get();
                               return mode_text(s.robot->mode().mode);
                             })
      .def_property_readonly("q", [](const LawState& s) { return array_of(s.get().state.q); })
      .def_property_readonly("pose",
                             [](const LawState& s) {
                               const State& st = s.get().state;
                               return array_of({st.x, st.y, st.theta});
                             })
      .def_property_readonly("ee",
                             [](const LawState& s) {
                               const Vec2& p = s.get().kin.p_e;
                               return array_of({p.x(), p.y()});
                             })
      .def_property_readonly("J", [](const LawState& s) { return matrix_of(s.get().kin.J); })
      .def_property_readonly("jpinv",
                             [](const LawState& s) {
                               // The midpoint's kinematics skip sigma_min (Scope::Laws).
                               const double sq = min_eigenvalue_sym2(s.get().kin.JJt);
                               return sq > 0.0 ? 1.0 / std::sqrt(sq) : HUGE_VAL;
                             })
      .def_property_readonly("d_feas",
                             [](LawState& s) {
                               const EDesiredQuery& q = s.get();
                               if (!s.full_valid) {
                                 compute_kinematics(s.robot->robot_spec().robot, q.state, s.full);
                                 s.full_valid = true;
                               }
                               return s.full.d_feas;
                             })
      .def_property_readonly("align", [](const LawState& s) { return s.get().kin.align; });

  pyb::class_<PySimulation>(m, "Simulation", "One robot stepped as mmsim-headless run steps it; see docs/python.md.")
      .def(pyb::init<const PyScenario&, pyb::object>(), pyb::arg("scenario"), pyb::arg("e_law") = pyb::none())
      .def("step", &PySimulation::step, pyb::arg("n") = 1, "Steps n times sim.dt.")
      .def("reset", &PySimulation::reset, "Back to t = 0.")
      .def("set_target", &PySimulation::set_target, pyb::arg("x"), pyb::arg("y"),
           "A new set-point for the EE [m], as the window's target.")
      .def_property_readonly("t", [](const PySimulation& s) { return s.sim().time(); })
      .def_property_readonly("steps", [](const PySimulation& s) { return s.sim().step_count(); })
      .def_property_readonly("dt", [](const PySimulation& s) { return s.spec().sim.dt; })
      .def_property_readonly("mode", [](const PySimulation& s) { return mode_text(s.sim().mode().mode); })
      .def_property_readonly("transition",
                             [](const PySimulation& s) {
                               const ModeState& m = s.sim().mode();
                               return pyb::make_tuple(mode_text(m.from), mode_text(m.to));
                             })
      .def_property_readonly("q", [](const PySimulation& s) { return array_of(s.sim().state().q); })
      .def_property_readonly("pose",
                             [](const PySimulation& s) {
                               const State& st = s.sim().state();
                               return array_of({st.x, st.y, st.theta});
                             })
      .def_property_readonly("ee",
                             [](const PySimulation& s) {
                               const Vec2& p = s.sim().kinematics().p_e;
                               return array_of({p.x(), p.y()});
                             })
      .def_property_readonly("ref",
                             [](const PySimulation& s) {
                               const Vec2& p = s.sim().reference().p;
                               return array_of({p.x(), p.y()});
                             })
      .def_property_readonly("J", [](const PySimulation& s) { return matrix_of(s.sim().kinematics().J); })
      .def_property_readonly("jpinv", [](const PySimulation& s) { return s.sim().kinematics().jpinv(); })
      .def_property_readonly("d_feas", [](const PySimulation& s) { return s.sim().kinematics().d_feas; })
      .def_property_readonly("align", [](const PySimulation& s) { return s.sim().kinematics().align; })
      .def_property_readonly("path_s", [](const PySimulation& s) { return s.sim().path_s(); })
      .def_property_readonly("controls",
                             [](const PySimulation& s) {
                               const Controls& u = s.sim().controls();
                               return pyb::make_tuple(u.u_v, u.u_w, array_of(u.u_q));
                             })
      .def_property_readonly("_summary_json",
                             [](const PySimulation& s) { return summary_json(s.monitored().summary()); })
      .def("_trace_row", [](const PySimulation& s) {
        const TraceLayout layout = trace_layout(s.spec());
        std::vector<unsigned char> row;
        append_trace_row(s.monitored().run(), layout.row_bytes, row);
        return trace_array(layout, row);
      });
}

}  // namespace mm::py

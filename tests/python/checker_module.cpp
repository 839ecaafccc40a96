// mmsim_checker: the suite's guarantee checker (tests/support/
// guarantee_checker.hpp) for the Python tests, so that a run stepped from
// Python, with a user's e law, is checked by the same rules as the C++
// tests' runs. It takes an mmsim.Simulation, a type of mmsim._core
// (pybind11 shares registered types between modules).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "support/guarantee_checker.hpp"

namespace pyb = pybind11;

PYBIND11_MODULE(mmsim_checker, m) {
  pyb::module_::import("mmsim._core");
  pyb::class_<mm::testing::GuaranteeChecker>(m, "GuaranteeChecker")
      .def(pyb::init([](const mm::py::PySimulation& s) {
             return new mm::testing::GuaranteeChecker(s.sim().robot_spec(), s.sim().sim_params());
           }),
           pyb::arg("simulation"))
      .def(
          "observe", [](mm::testing::GuaranteeChecker& c, const mm::py::PySimulation& s) { c.observe(s.sim()); },
          pyb::arg("simulation"), "Call on the initial state and after every step.")
      .def_property_readonly("violations",
                             [](const mm::testing::GuaranteeChecker& c) {
                               std::vector<std::pair<double, std::string>> out;
                               for (const mm::testing::Violation& v : c.violations()) out.emplace_back(v.t, v.what);
                               return out;
                             })
      .def("report", &mm::testing::GuaranteeChecker::report, pyb::arg("max_lines") = 5)
      .def_readonly("max_jpinv_guarded", &mm::testing::GuaranteeChecker::max_jpinv_guarded)
      .def_readonly("min_d_feas", &mm::testing::GuaranteeChecker::min_d_feas)
      .def_readonly("max_drift_mp", &mm::testing::GuaranteeChecker::max_drift_mp)
      .def_readonly("max_jump", &mm::testing::GuaranteeChecker::max_jump)
      .def_property_readonly("sequence", [](const mm::testing::GuaranteeChecker& c) {
        return std::string(c.sequence.begin(), c.sequence.end());
      });
}

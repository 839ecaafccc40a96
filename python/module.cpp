// The extension module mmsim._core; the package mmsim (mmsim/__init__.py)
// is the API on top of it (docs/python.md).
#include <cstdio>

#include "bindings.hpp"
#include "core/control/mode.hpp"
#include "core/io/scenario_loader.hpp"
#include "scene/notation.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/input_error.hpp"

PYBIND11_MODULE(_core, m) {
  namespace pyb = pybind11;
  m.doc() = "mmsim's core, world, scene and renderer for Python (docs/python.md)";
  // Bad input: the CLI's message, and the key it names.
  static pyb::exception<mm::InputError> input_error(m, "InputError", PyExc_ValueError);
  static pyb::exception<mm::IoError> io_error(m, "IoError", PyExc_OSError);
  pyb::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mm::InputError& e) {
      pyb::object error = pyb::reinterpret_borrow<pyb::object>(input_error.ptr())(e.what());
      error.attr("key") = e.key();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const mm::IoError& e) {
      PyErr_SetString(io_error.ptr(), e.what());
    }
  });
  // The mode table (core/control/mode.hpp): letter, name and colour, for
  // mmsim.plot.
  m.def("_modes", [] {
    pyb::list out;
    for (const mm::ModeInfo& info : mm::kModeTable) {
      char colour[8];
      std::snprintf(colour, sizeof colour, "#%06X", static_cast<unsigned>(info.srgb));
      out.append(pyb::make_tuple(std::string(1, info.letter), info.name, colour));
    }
    return out;
  });
  // The package's own scenarios and fonts (mmsim/__init__.py): for this
  // process only, not through the environment its children inherit.
  m.def("_set_data_dirs", [](const std::string& scenarios, const std::string& fonts) {
    mm::set_own_scenario_dir(scenarios);
    mm::scene::set_font_dir(fonts);
  });
  mm::py::bind_scenario(m);
  mm::py::bind_run(m);
  mm::py::bind_simulation(m);
  mm::py::bind_render(m);
  mm::py::bind_sweep(m);
}

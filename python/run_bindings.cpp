// mmsim.run: the loop of `mmsim-headless run` (world/monitored_run.hpp),
// its trace rows as a numpy structured array and its JSON summary.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "bindings.hpp"
#include "core/sim/summary_format.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/input_error.hpp"

namespace mm::py {

namespace {

// Writes a row's fields into a packed record: a double per number, a
// UCS-4 code unit per mode letter (numpy's 'U1').
struct RecordSink {
  unsigned char* at;
  void number(double v) {
    std::memcpy(at, &v, sizeof v);
    at += sizeof v;
  }
  void letter(char c) {
    const std::uint32_t code = static_cast<unsigned char>(c);
    std::memcpy(at, &code, sizeof code);
    at += sizeof code;
  }
};

}  // namespace

TraceLayout trace_layout(const RunSpec& spec) {
  pyb::list fields;
  std::size_t bytes = 0;
  for (const TraceColumn& c : trace_columns(spec)) {
    fields.append(pyb::make_tuple(c.name, c.letter ? "<U1" : "<f8"));
    bytes += c.letter ? 4 : 8;
  }
  return {pyb::dtype::from_args(fields), bytes};
}

void append_trace_row(const Run& run, std::size_t row_bytes, std::vector<unsigned char>& rows) {
  const std::size_t at = rows.size();
  rows.resize(at + row_bytes);
  RecordSink sink{rows.data() + at};
  visit_trace_row(run, sink);
}

pyb::array trace_array(const TraceLayout& layout, const std::vector<unsigned char>& rows) {
  const auto n = static_cast<pyb::ssize_t>(rows.size() / layout.row_bytes);
  pyb::array out(layout.dtype, std::vector<pyb::ssize_t>{n});
  if (n > 0) std::memcpy(out.mutable_data(), rows.data(), rows.size());
  return out;
}

std::pair<std::vector<unsigned char>, std::string> run_monitored(MonitoredRun& monitored, long steps, long every,
                                                                 bool with_trace, const TraceLayout& layout) {
  std::vector<unsigned char> rows;
  if (with_trace) rows.reserve(static_cast<std::size_t>(steps / every + 2) * layout.row_bytes);
  const auto wall0 = std::chrono::steady_clock::now();
  const Run& run = monitored.run();
  if (with_trace) append_trace_row(run, layout.row_bytes, rows);
  for (long k = 1; k <= steps; ++k) {
    monitored.step();
    if (with_trace && (k % every == 0 || k == steps)) append_trace_row(run, layout.row_bytes, rows);
    if (!run.finite()) {
      throw std::runtime_error("internal error: the state became non-finite at t = " + std::to_string(run.time()) +
                               " s");
    }
  }
  RunSummary s = monitored.summary();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return {std::move(rows), summary_json(s)};
}

void bind_run(pyb::module_& m) {
  m.def(
      "_run",
      [](const PyScenario& scenario, std::optional<double> duration_arg, long every, bool with_trace,
         pyb::object e_law) {
        // A copy: the run goes on without the GIL, while another thread may
        // give the scenario new values.
        const RunSpec spec = scenario.spec;
        const double duration = duration_arg.value_or(spec.sim.duration);
        if (!(duration > 0) || !std::isfinite(duration)) {
          throw InputError("duration", "duration " + std::to_string(duration) + ": expected a number > 0 [s]");
        }
        if (duration / spec.sim.dt > 1e10) {
          throw InputError("duration", "duration " + std::to_string(duration) + ": more than 1e10 steps of sim.dt");
        }
        if (every < 1) throw InputError("trace_every", "trace_every " + std::to_string(every) + ": expected >= 1");
        const TraceLayout layout = trace_layout(spec);
        const long steps = std::lround(duration / spec.sim.dt);
        std::pair<std::vector<unsigned char>, std::string> out;
        if (e_law.is_none()) {
          pyb::gil_scoped_release nogil;  // the run touches no Python object
          MonitoredRun monitored(spec);
          out = run_monitored(monitored, steps, every, with_trace, layout);
        } else {
          // The law is Python: the run holds the GIL, as Simulation's steps do.
          check_one_robot(spec, "run(e_law=...)");
          PyLaw law(std::move(e_law));
          MonitoredRun monitored(spec);
          law.drive(monitored.run().robot(0));
          monitored.reset();  // t = 0 again, the first mode chosen with the law
          out = run_monitored(monitored, steps, every, with_trace, layout);
        }
        pyb::object trace = with_trace ? pyb::object(trace_array(layout, out.first)) : pyb::none();
        return pyb::make_tuple(trace, out.second);
      },
      pyb::arg("scenario"), pyb::arg("duration") = pyb::none(), pyb::arg("trace_every") = 1, pyb::arg("trace") = true,
      pyb::arg("e_law") = pyb::none());
  m.def("_trace_dtype", [](const PyScenario& s) { return trace_layout(s.spec).dtype; });
}

}  // namespace mm::py

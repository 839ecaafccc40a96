// mmsim.sweep: the samples of `mmsim-headless sweep`, run through the same
// study::run_range, as the CSV's header and rows (mmsim/__init__.py turns
// them into a structured array).
#include <pybind11/stl.h>

#include <cmath>
#include <thread>

#include "bindings.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_runner.hpp"
#include "core/util/input_error.hpp"

namespace mm::py {

void bind_sweep(pyb::module_& m) {
  m.def(
      "_sweep",
      [](const PyScenario& s, long samples, std::uint64_t seed, long threads, std::optional<double> duration,
         const std::vector<std::string>& vary, std::optional<double> margin, std::optional<double> target_radius,
         bool early_stop) {
        if (samples < 1) throw InputError("samples", "samples = " + std::to_string(samples) + ": expected >= 1");
        if (threads < 0 || threads > 1024) {
          throw InputError("threads", "threads = " + std::to_string(threads) + ": expected 0 (every core) to 1024");
        }
        if (duration && !(std::isfinite(*duration) && *duration > 0))
          throw InputError("duration", "duration: expected a finite number > 0 [s]");
        if (margin && !(std::isfinite(*margin) && *margin >= 0))
          throw InputError("margin", "margin: expected a finite number >= 0");
        if (target_radius && !(std::isfinite(*target_radius) && *target_radius > 0))
          throw InputError("target_radius", "target_radius: expected a finite number > 0");
        study::SweepSpec spec;
        spec.scenario_arg = s.arg;
        spec.sets = s.overrides;
        for (const std::string& v : vary) spec.varies.push_back(study::parse_vary(v));
        spec.seed = seed;
        spec.samples = samples;
        spec.duration = duration;
        if (margin) spec.draw.margin = *margin;
        if (target_radius) spec.draw.target_radius = *target_radius;
        spec.early_stop = early_stop;
        const RunSpec base = study::load_sweep_base(spec);
        study::check_step_count(spec, base);
        if (threads == 0) {
          const unsigned hw = std::thread::hardware_concurrency();
          threads = hw > 0 ? hw : 1;
        }
        std::vector<std::string> vary_keys;
        for (const study::VaryRange& v : spec.varies) vary_keys.push_back(v.key);
        const study::CsvLayout layout = study::csv_layout(vary_keys, base);
        const std::vector<std::string> columns = study::split_csv(study::csv_header(layout));
        std::vector<std::vector<std::string>> rows;
        rows.reserve(static_cast<std::size_t>(samples));
        {
          pyb::gil_scoped_release nogil;
          study::RunnerHooks hooks;
          hooks.on_result = [&](const study::SampleResult& r) {
            rows.push_back(study::split_csv(study::csv_row(r, layout)));
          };
          study::run_range(spec, base, {0, samples}, static_cast<int>(threads), hooks);
        }
        return pyb::make_tuple(columns, study::csv_column_types(layout), rows);
      },
      pyb::arg("scenario"), pyb::arg("samples"), pyb::arg("seed"), pyb::arg("threads"), pyb::arg("duration"),
      pyb::arg("vary"), pyb::arg("margin"), pyb::arg("target_radius"), pyb::arg("early_stop"));
}

}  // namespace mm::py

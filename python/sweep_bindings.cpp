// mmsim.sweep: the samples of `mmsim-headless sweep`, run through the same
// study::run_range, as the CSV's header and rows (mmsim/__init__.py turns
// them into a structured array).
#include <pybind11/stl.h>

#include <cmath>
#include <tuple>
#include <utility>
#include <thread>

#include "bindings.hpp"
#include "core/study/paired_compare.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sample_run.hpp"
#include "core/study/sweep_runner.hpp"
#include "core/util/input_error.hpp"

namespace mm::py {

void bind_sweep(pyb::module_& m) {
  m.def(
      "_sweep",
      [](const PyScenario& s, long samples, std::uint64_t seed, long threads, std::optional<double> duration,
         const std::vector<std::string>& vary, std::optional<double> margin, std::optional<double> target_radius,
         bool early_stop, std::optional<std::string> compare, pyb::object e_law) {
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
        if (compare) spec.compare = study::parse_compare(*compare);
        const RunSpec base = study::load_sweep_base(spec);
        study::check_step_count(spec, base);
        if (threads == 0) {
          const unsigned hw = std::thread::hardware_concurrency();
          threads = hw > 0 ? hw : 1;
        }
        std::vector<std::string> vary_keys;
        for (const study::VaryRange& v : spec.varies) vary_keys.push_back(v.key);
        const study::CsvLayout layout =
            study::csv_layout(vary_keys, base, spec.compare ? spec.compare->key : std::string());
        const long row_count = study::row_count(spec);
        const std::vector<std::string> columns = study::split_csv(study::csv_header(layout));
        std::vector<std::vector<std::string>> rows;
        rows.reserve(static_cast<std::size_t>(row_count));
        if (!e_law.is_none()) {
          // A Python law runs with the GIL: one sample after another on
          // this thread (docs/performance.md, "A Python e law").
          check_one_robot(base, "sweep(e_law=...)");
          PyLaw law(e_law);
          for (long i = 0; i < row_count; ++i) {
            const study::SampleResult r =
                study::run_sample(study::build_sample(spec, base, i), spec.duration, spec.early_stop,
                                  [&](Simulation& robot) { law.drive(robot); });
            rows.push_back(study::split_csv(study::csv_row(r, layout)));
          }
        } else {
          pyb::gil_scoped_release nogil;
          study::RunnerHooks hooks;
          hooks.on_result = [&](const study::SampleResult& r) {
            rows.push_back(study::split_csv(study::csv_row(r, layout)));
          };
          study::run_range(spec, base, {0, row_count}, static_cast<int>(threads), hooks);
        }
        return pyb::make_tuple(columns, study::csv_column_types(layout), rows);
      },
      pyb::arg("scenario"), pyb::arg("samples"), pyb::arg("seed"), pyb::arg("threads"), pyb::arg("duration"),
      pyb::arg("vary"), pyb::arg("margin"), pyb::arg("target_radius"), pyb::arg("early_stop"), pyb::arg("compare"),
      pyb::arg("e_law"));

  // mmsim.compare: each row as (sample, status, converged, t_converged,
  // the viol_* flags in the columns' order), as digest_row reads a CSV row.
  using Row = std::tuple<long, std::string, bool, double, std::vector<bool>>;
  m.def(
      "_compare",
      [](const std::vector<Row>& a, const std::vector<Row>& b, const std::string& label_a, const std::string& label_b,
         std::uint64_t seed, int resamples) {
        if (resamples < 1)
          throw InputError("resamples", "resamples = " + std::to_string(resamples) + ": expected >= 1");
        const auto digests = [](const std::vector<Row>& rows) {
          std::vector<study::RowDigest> out;
          for (const auto& [sample, status, converged, t, flags] : rows) {
            study::RowDigest d;
            d.index = d.sample = sample;
            d.status = status;
            d.converged = converged;
            d.t_converged = t;
            std::size_t k = 0;
            for (const GuaranteeInfo& g : kGuaranteeTable) {
              if (g.column && k < flags.size()) d.broke[static_cast<std::size_t>(g.guarantee)] = flags[k++];
            }
            out.push_back(d);
          }
          return out;
        };
        study::PairedComparison c = study::compare_paired(digests(a), digests(b), seed, resamples);
        c.a.label = label_a;
        c.b.label = label_b;
        pyb::dict out;
        for (const auto& [name, side] : {std::pair<const char*, const study::PairedSide*>{"a", &c.a}, {"b", &c.b}}) {
          pyb::dict violations;
          for (const GuaranteeInfo& g : kGuaranteeTable) {
            if (g.column) violations[g.column] = side->broke[static_cast<std::size_t>(g.guarantee)];
          }
          out[name] = pyb::dict(pyb::arg("rows") = side->rows, pyb::arg("rejected") = side->rejected,
                                pyb::arg("converged") = side->converged, pyb::arg("faster") = side->faster,
                                pyb::arg("violations") = violations);
        }
        out["pairs"] = c.pairs;
        out["neither_faster"] = c.ties;
        out["both_converged"] = c.both_converged;
        out["differences"] = c.differences;
        out["median"] = c.median;
        out["interval"] = pyb::make_tuple(c.low, c.high);
        out["text"] = study::paired_text(c);
        return out;
      },
      pyb::arg("a"), pyb::arg("b"), pyb::arg("label_a"), pyb::arg("label_b"), pyb::arg("seed"), pyb::arg("resamples"));
}

}  // namespace mm::py

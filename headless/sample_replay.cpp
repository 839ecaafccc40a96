#include "sample_replay.hpp"

#include <cmath>
#include <sstream>

#include "core/util/input_error.hpp"
#include "core/study/sweep_csv.hpp"

namespace mm::headless {

std::optional<SampleReplay> sample_replay(const Args& a) {
  if (!a.values.count("sample")) {
    for (const char* name : {"seed", "margin", "target-radius", "samples"}) {
      if (a.values.count(name))
        throw InputError(std::string("--") + name, std::string("option '--") + name + "' needs --sample I");
    }
    if (!a.varies.empty()) throw InputError("--vary", "option '--vary' needs --sample I");
    return std::nullopt;
  }
  const std::uint64_t index = get_index(a, "sample", 0);
  if (index > 1000000000000ull) throw InputError("--sample", "option '--sample': at most 1e12");
  SampleReplay r;
  // --samples is optional here: with it, the sweep's command line works as it is.
  const long samples = a.get_count("samples", static_cast<long>(index) + 1);
  if (static_cast<long>(index) >= samples) {
    throw InputError("--sample", "option '--sample " + std::to_string(index) + "': a sweep of --samples " +
                                     std::to_string(samples) + " has indices 0 to " + std::to_string(samples - 1));
  }
  r.spec = sweep_spec_from(a, samples);
  const RunSpec base = study::load_sweep_base(r.spec);
  r.setup = study::build_sample(r.spec, base, static_cast<long>(index));
  if (!r.setup.run) {
    throw InputError("--sample", "sample " + std::to_string(index) + " is rejected by the sweep: " + r.setup.reason);
  }
  r.run = *r.setup.run;
  return r;
}

std::string sample_csv(const SampleReplay& r, const RunSummary& summary) {
  study::SampleResult res;
  res.index = r.setup.index;
  res.vary_values = r.setup.vary_values;
  res.robots = study::robot_draws(r.run);
  res.summary = summary;
  std::vector<std::string> keys;
  for (const study::VaryRange& v : r.spec.varies) keys.push_back(v.key);
  const study::CsvLayout layout = study::csv_layout(keys, r.run);
  return study::csv_header(layout) + "\n" + study::csv_row(res, layout) + "\n";
}

std::string sample_text(const SampleReplay& r) {
  std::ostringstream o;
  o.precision(10);
  o << "sample           " << r.setup.index << " (seed " << r.spec.seed << ")\n";
  for (size_t i = 0; i < r.spec.varies.size(); ++i) {
    o << "  " << r.spec.varies[i].key << " = " << r.setup.vary_values[i] << "\n";
  }
  for (std::size_t k = 0; k < r.run.robots.size(); ++k) {
    const RobotSpec& s = r.run.robots[k];
    o << "  ";
    if (r.run.cooperative()) o << "robot " << k << ": ";
    o << "q0 =";
    for (int i = 0; i < s.robot.n; ++i) o << " " << s.initial.q[i];
    o << ", theta0 = " << s.initial.theta;
    if (r.run.cooperative()) {
      o << ", platform = (" << s.initial.x << ", " << s.initial.y << ")\n";
    } else {
      const Vec2& target = r.run.references[k].target;
      o << ", target = (" << target.x() << ", " << target.y() << ")\n";
    }
  }
  return o.str();
}

}  // namespace mm::headless

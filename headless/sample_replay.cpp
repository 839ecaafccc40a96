#include "sample_replay.hpp"

#include <cmath>
#include <sstream>

#include "core/util/input_error.hpp"
#include "core/sim/interval_budget.hpp"
#include "core/study/sweep_csv.hpp"

namespace mm::cli {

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
  const Scenario base = study::load_sweep_base(r.spec);
  r.setup = study::build_sample(r.spec, base, static_cast<long>(index));
  if (!r.setup.scenario) {
    throw InputError("--sample", "sample " + std::to_string(index) + " is rejected by the sweep: " + r.setup.reason);
  }
  r.scenario = *r.setup.scenario;
  // The sweep rejects a sample whose own run chatters (study/sample_run.cpp).
  Scenario as_swept = r.scenario;
  if (r.spec.duration) as_swept.sim.duration = *r.spec.duration;
  const IntervalCount count = count_mode_intervals(as_swept);
  if (!as_swept.world.push.enabled && count.over()) {
    throw InputError("--sample",
                     "sample " + std::to_string(index) + " is rejected by the sweep: " + chatter_message(count));
  }
  return r;
}

std::string sample_csv(const SampleReplay& r, const RobotSummary& summary) {
  study::SampleResult res;
  res.index = r.setup.index;
  res.vary_values = r.setup.vary_values;
  res.n = r.scenario.robot.n;
  res.q0 = r.scenario.initial.q;
  res.theta0 = r.scenario.initial.theta;
  res.target = r.scenario.path.target;
  res.summary = summary;
  study::flag_violations(r.scenario, res);
  std::vector<std::string> keys;
  for (const study::VaryRange& v : r.spec.varies) keys.push_back(v.key);
  return study::csv_header(keys, res.n) + "\n" + study::csv_row(res, static_cast<int>(keys.size()), res.n) + "\n";
}

std::string sample_text(const SampleReplay& r) {
  std::ostringstream o;
  o.precision(10);
  o << "sample           " << r.setup.index << " (seed " << r.spec.seed << ")\n";
  for (size_t i = 0; i < r.spec.varies.size(); ++i) {
    o << "  " << r.spec.varies[i].key << " = " << r.setup.vary_values[i] << "\n";
  }
  o << "  q0 =";
  for (int i = 0; i < r.scenario.robot.n; ++i) o << " " << r.scenario.initial.q[i];
  o << ", theta0 = " << r.scenario.initial.theta << ", target = (" << r.scenario.path.target.x() << ", "
    << r.scenario.path.target.y() << ")\n";
  return o.str();
}

}  // namespace mm::cli

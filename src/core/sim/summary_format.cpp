#include "core/sim/summary_format.hpp"
#include "core/util/number_text.hpp"

#include <cmath>
#include <sstream>

namespace mm {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return number_text(v, NumberStyle::Digits10);
}

namespace {
std::string jnum(double v) { return json_number(v); }

// Each broken guarantee: {"guarantee": NAME, "t_first": T, "worst": V, "steps": N}.
std::string breaches_json(const RobotSummary& s) {
  std::ostringstream o;
  o << "[";
  bool first = true;
  for (int g = 0; g < static_cast<int>(Guarantee::Count); ++g) {
    const Breach& b = s.broken[g];
    if (b.steps == 0) continue;
    o << (first ? "" : ", ") << "{\"guarantee\": \"" << guarantee_name(static_cast<Guarantee>(g))
      << "\", \"t_first\": " << jnum(b.t_first) << ", \"worst\": " << jnum(b.worst) << ", \"steps\": " << b.steps
      << "}";
    first = false;
  }
  o << "]";
  return o.str();
}
}  // namespace

std::string robot_summary_json(const RobotSummary& s) {
  std::ostringstream o;
  o << "{\"ok\": " << (s.ok() ? "true" : "false")
    << ", \"guarantees_kept\": " << (s.guarantees_kept() ? "true" : "false") << ", \"violations\": " << breaches_json(s)
    << ", \"converged\": " << (s.converged ? "true" : "false") << ", \"t_converged\": " << jnum(s.t_converged)
    << ", \"final_error\": " << jnum(s.final_error) << ", \"intervals\": {\"e\": " << s.intervals[0]
    << ", \"m\": " << s.intervals[1] << ", \"p\": " << s.intervals[2] << ", \"t\": " << s.intervals[3] << "}"
    << ", \"max_jpinv_e\": " << jnum(s.max_jpinv_e) << ", \"min_d_feas\": " << jnum(s.min_d_feas)
    << ", \"max_ee_drift_mp\": " << jnum(s.max_ee_drift_mp) << ", \"track_max_e\": " << jnum(s.track_max_e)
    << ", \"track_rms_e\": " << jnum(s.track_rms_e) << ", \"track_steps_e\": " << s.track_steps_e
    << ", \"push_distance\": " << jnum(s.push_distance) << ", \"steps\": " << s.steps
    << ", \"wall_overlap_steps\": " << s.wall_overlap_steps << ", \"wall_s\": " << jnum(s.wall_s) << "}";
  return o.str();
}

std::string robot_summary_text(const RobotSummary& s) {
  std::ostringstream o;
  o.precision(6);
  o << "result           "
    << (s.ok()                ? "ok: converged, every guarantee kept"
        : s.guarantees_kept() ? "not converged (every guarantee kept)"
                              : "GUARANTEE BROKEN (see below)");
  for (int g = 0; g < static_cast<int>(Guarantee::Count); ++g) {
    const Breach& b = s.broken[g];
    if (b.steps == 0) continue;
    o << "\nbroken           " << guarantee_name(static_cast<Guarantee>(g)) << ": first at t = " << b.t_first
      << " s, worst " << b.worst << ", " << b.steps << " steps";
  }
  o << "\nconverged        " << (s.converged ? "yes" : "no");
  if (s.converged) o << " (at t = " << s.t_converged << " s)";
  o << "\nfinal error      " << s.final_error << " m"
    << "\nintervals        e " << s.intervals[0] << ", m " << s.intervals[1] << ", p " << s.intervals[2] << ", t "
    << s.intervals[3] << "\nmax ||J^+|| in e " << s.max_jpinv_e << "\nmin d(q, F^c)    " << s.min_d_feas
    << "\nmax EE drift m/p " << s.max_ee_drift_mp << " m";
  if (s.track_steps_e > 0) {
    o << "\ntracking in e    max " << s.track_max_e << " m, rms " << s.track_rms_e << " m over " << s.track_steps_e
      << " steps";
  }
  if (std::isfinite(s.push_distance)) o << "\nprop to goal     " << s.push_distance << " m";
  o << "\nsteps            " << s.steps << "\nwall overlaps    " << s.wall_overlap_steps << " steps\nwall time        "
    << s.wall_s << " s\n";
  return o.str();
}

namespace {

// A single-robot run's summary is its robot's, with the run's wall time.
bool single(const RunSummary& s) { return s.robots.size() == 1 && !s.transport; }
RobotSummary only_robot(const RunSummary& s) {
  RobotSummary r = s.robots.front();
  r.wall_s = s.wall_s;
  return r;
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  if (single(s)) return robot_summary_json(only_robot(s));
  std::ostringstream o;
  o << "{\"converged\": " << (s.converged ? "true" : "false") << ", \"t_converged\": " << jnum(s.t_converged)
    << ", \"final_error\": " << jnum(s.final_error)
    << ", \"guarantees_kept\": " << (s.guarantees_kept() ? "true" : "false");
  if (s.transport) {
    const TransportSummary& t = *s.transport;
    o << ", \"path_finished\": " << (t.path_finished ? "true" : "false") << ", \"path_s\": " << jnum(t.path_s)
      << ", \"path_length\": " << jnum(t.path_length) << ", \"max_grasp_stretch\": " << jnum(t.max_grasp_stretch)
      << ", \"max_object_error\": " << jnum(t.max_object_error)
      << ", \"max_object_heading_error\": " << jnum(t.max_object_heading_error);
  }
  o << ", \"steps\": " << s.steps << ", \"wall_s\": " << jnum(s.wall_s) << ", \"robots\": [";
  for (std::size_t i = 0; i < s.robots.size(); ++i) o << (i ? ", " : "") << robot_summary_json(s.robots[i]);
  o << "]}";
  return o.str();
}

std::string summary_text(const RunSummary& s) {
  if (single(s)) return robot_summary_text(only_robot(s));
  std::ostringstream o;
  o.precision(6);
  o << "converged        " << (s.converged ? "yes" : "no");
  if (s.converged) o << " (at t = " << s.t_converged << " s)";
  o << "\nguarantees       " << (s.guarantees_kept() ? "every robot kept every one" : "BROKEN (see the robots below)");
  if (s.transport) {
    const TransportSummary& t = *s.transport;
    o << "\nobject path      s = " << t.path_s << " of " << t.path_length << " m"
      << (t.path_finished ? " (finished)" : "") << "\ngrasp stretch    " << t.max_grasp_stretch
      << " m (largest change of an EE-EE distance)\nobject error     " << t.max_object_error << " m, "
      << t.max_object_heading_error << " rad (largest)";
  }
  o << "\nsteps            " << s.steps << "\nwall time        " << s.wall_s << " s\n";
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSummary& r = s.robots[i];
    o << "robot " << i << ":\n  converged      " << (r.converged ? "yes" : "no") << "\n  final error    "
      << r.final_error << " m\n  intervals      e " << r.intervals[0] << ", m " << r.intervals[1] << ", p "
      << r.intervals[2] << ", t " << r.intervals[3] << "\n  max ||J^+|| e  " << r.max_jpinv_e << "\n  min d(q, F^c)  "
      << r.min_d_feas << "\n  max EE drift   " << r.max_ee_drift_mp << " m (m/p)\n";
    for (int g = 0; g < static_cast<int>(Guarantee::Count); ++g) {
      const Breach& b = r.broken[g];
      if (b.steps == 0) continue;
      o << "  broken         " << guarantee_name(static_cast<Guarantee>(g)) << ": first at t = " << b.t_first
        << " s, worst " << b.worst << ", " << b.steps << " steps\n";
    }
  }
  return o.str();
}

}  // namespace mm

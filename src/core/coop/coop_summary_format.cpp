#include "core/coop/coop_summary_format.hpp"

#include <cmath>
#include <sstream>

#include "core/sim/summary_format.hpp"

namespace mm {

namespace {
std::string jnum(double v) { return json_number(v); }
}  // namespace

std::string coop_summary_json(const CoopSummary& s) {
  std::ostringstream o;
  o << "{\"converged\": " << (s.converged ? "true" : "false") << ", \"t_converged\": " << jnum(s.t_converged)
    << ", \"final_error\": " << jnum(s.final_error)
    << ", \"path_finished\": " << (s.path_finished ? "true" : "false") << ", \"path_s\": " << jnum(s.path_s)
    << ", \"path_length\": " << jnum(s.path_length)
    << ", \"max_grasp_stretch\": " << jnum(s.max_grasp_stretch)
    << ", \"max_object_error\": " << jnum(s.max_object_error)
    << ", \"max_object_heading_error\": " << jnum(s.max_object_heading_error) << ", \"steps\": " << s.steps
    << ", \"wall_s\": " << jnum(s.wall_s) << ", \"robots\": [";
  for (std::size_t i = 0; i < s.robots.size(); ++i) o << (i ? ", " : "") << summary_json(s.robots[i]);
  o << "]}";
  return o.str();
}

std::string coop_summary_text(const CoopSummary& s) {
  std::ostringstream o;
  o.precision(6);
  o << "converged        " << (s.converged ? "yes" : "no");
  if (s.converged) o << " (at t = " << s.t_converged << " s)";
  o << "\nobject path      s = " << s.path_s << " of " << s.path_length << " m"
    << (s.path_finished ? " (finished)" : "") << "\ngrasp stretch    " << s.max_grasp_stretch
    << " m (largest change of an EE-EE distance)\nobject error     " << s.max_object_error << " m, "
    << s.max_object_heading_error << " rad (largest)\nsteps            " << s.steps << "\nwall time        "
    << s.wall_s << " s\n";
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RunSummary& r = s.robots[i];
    o << "robot " << i << ":\n  converged      " << (r.converged ? "yes" : "no") << "\n  final error    "
      << r.final_error << " m\n  intervals      e " << r.intervals[0] << ", m " << r.intervals[1] << ", p "
      << r.intervals[2] << ", t " << r.intervals[3] << "\n  max ||J^+|| e  " << r.max_jpinv_e
      << "\n  min d(q, F^c)  " << r.min_d_feas << "\n  max EE drift   " << r.max_ee_drift_mp << " m (m/p)\n";
  }
  return o.str();
}

}  // namespace mm

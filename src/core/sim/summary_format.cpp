#include "core/sim/summary_format.hpp"

#include <cmath>
#include <sstream>

namespace mm {

namespace {
// JSON has no inf/nan: print null for those.
std::string jnum(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
}  // namespace

std::string summary_json(const RunSummary& s) {
  std::ostringstream o;
  o << "{\"converged\": " << (s.converged ? "true" : "false")
    << ", \"t_converged\": " << jnum(s.t_converged) << ", \"final_error\": " << jnum(s.final_error)
    << ", \"intervals\": {\"e\": " << s.intervals[0] << ", \"m\": " << s.intervals[1]
    << ", \"p\": " << s.intervals[2] << ", \"t\": " << s.intervals[3] << "}"
    << ", \"max_jpinv_e\": " << jnum(s.max_jpinv_e) << ", \"min_d_feas\": " << jnum(s.min_d_feas)
    << ", \"max_ee_drift_mp\": " << jnum(s.max_ee_drift_mp) << ", \"steps\": " << s.steps
    << ", \"wall_overlap_steps\": " << s.wall_overlap_steps
    << ", \"wall_s\": " << jnum(s.wall_s) << "}";
  return o.str();
}

std::string summary_text(const RunSummary& s) {
  std::ostringstream o;
  o.precision(6);
  o << "converged        " << (s.converged ? "yes" : "no");
  if (s.converged) o << " (at t = " << s.t_converged << " s)";
  o << "\nfinal error      " << s.final_error << " m"
    << "\nintervals        e " << s.intervals[0] << ", m " << s.intervals[1] << ", p "
    << s.intervals[2] << ", t " << s.intervals[3] << "\nmax ||J^+|| in e " << s.max_jpinv_e
    << "\nmin d(q, F^c)    " << s.min_d_feas << "\nmax EE drift m/p " << s.max_ee_drift_mp
    << " m\nsteps            " << s.steps << "\nwall overlaps    " << s.wall_overlap_steps
    << " steps\nwall time        " << s.wall_s << " s\n";
  return o.str();
}

}  // namespace mm

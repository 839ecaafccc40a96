// The CSV trace of a cooperative run. Header (robots 0 .. N-1):
//   t,s,rate,obj_ref_x,obj_ref_y,obj_ref_phi,obj_x,obj_y,obj_phi,r0.mode,...,r1.mode,...
// s: the shared path parameter [m]; rate: its ds/dt over the path speed for
// the step that starts at the row; obj_ref_*: the object's reference pose
// at s [m, rad]; obj_*: the pose that best fits the EEs (CoopSimulation::
// fitted_pose); then one block per robot, "rI." + the single-robot columns
// after t (trace_writer.hpp). Same number format as the single trace.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/coop/coop_simulation.hpp"
#include "core/sim/trace_writer.hpp"

namespace mm {

class CoopTraceWriter {
 public:
  CoopTraceWriter(std::ostream& out, const CoopScenario& scenario);
  void write_header();
  void write_row(const CoopSimulation& sim);

 private:
  void num(double v);
  std::ostream& out_;
  std::vector<TraceWriter> robots_;
};

}  // namespace mm

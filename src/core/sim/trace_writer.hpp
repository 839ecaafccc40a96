// The CSV trace of a run. One robot without a transport (n joints):
//   t,mode,from,to,x,y,theta,q1..qn,ee_x,ee_y,ref_x,ref_y,u_v,u_w,u_q1..u_qn,jpinv,d_feas,align,s
// Several robots: after t, one block of those columns per robot, each
// prefixed "rI." (I from 0). A transport adds, after t:
//   s,rate,obj_ref_x,obj_ref_y,obj_ref_phi,obj_x,obj_y,obj_phi
// s: the shared path parameter [m]; rate: its ds/dt over the path speed for
// the step that starts at the row; obj_ref_*: the object's reference pose
// at s [m, rad]; obj_*: the pose that best fits the EEs (Run::fitted_pose).
// Units: s, m, rad; u_* are the controls applied over the step that starts
// at the row. Numbers are printed locale-independently with 10 significant
// digits, so identical runs give byte-identical files.
#pragma once

#include <ostream>
#include <string_view>

#include "core/sim/run.hpp"

namespace mm {

class TraceWriter {
 public:
  TraceWriter(std::ostream& out, const RunSpec& spec);
  void write_header();
  void write_row(const Run& run);

 private:
  void header_columns(std::string_view prefix, int n_joints);
  void robot_fields(const Simulation& sim);
  void num(double v);
  std::ostream& out_;
  const RunSpec* spec_;
};

}  // namespace mm

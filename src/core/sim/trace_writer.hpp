// The CSV trace of a run. Header (n joints):
//   t,mode,from,to,x,y,theta,q1..qn,ee_x,ee_y,ref_x,ref_y,u_v,u_w,u_q1..u_qn,jpinv,d_feas,align,s
// Units: s, m, rad; u_* are the controls applied over the step that starts
// at the row. Numbers are printed locale-independently with 10 significant
// digits, so identical runs give byte-identical files.
#pragma once

#include <ostream>
#include <string_view>

#include "core/sim/simulation.hpp"

namespace mm {

class TraceWriter {
 public:
  TraceWriter(std::ostream& out, int n_joints);
  void write_header();
  void write_row(const Simulation& sim);
  // The columns after t, each name prefixed (the cooperative trace writes
  // one block per robot, "r0.mode,r0.from,..."), each field after a comma.
  void write_header_columns(std::string_view prefix);
  void write_fields(const Simulation& sim);

 private:
  void num(double v);
  std::ostream& out_;
  int n_;
};

}  // namespace mm

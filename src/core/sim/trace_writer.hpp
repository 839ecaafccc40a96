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
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/run.hpp"

namespace mm {

// The trace's columns in order, as the header names them; letter: the
// column holds a mode letter (mode, from, to), else a number.
struct TraceColumn {
  std::string name;
  bool letter = false;
};
std::vector<TraceColumn> trace_columns(const RunSpec& spec);

// The column prefix of robot i (from 0) in a run of several: "r0.", "r1.", ...
// (the sweep's results use it too, study/sweep_csv.hpp).
std::string robot_column_prefix(int i);

// One row's fields in the order of trace_columns(): sink.number(double) for
// a number, sink.letter(char) for a mode letter. The CSV writer below and
// other front ends (the Python module) read rows through it.
template <class Sink>
void visit_trace_row(const Run& run, Sink& sink);

class TraceWriter {
 public:
  // The columns are taken from spec now: the writer keeps no reference to
  // it (the window replaces its run, same columns, while a trace is open).
  TraceWriter(std::ostream& out, const RunSpec& spec);
  void write_header();
  void write_row(const Run& run);

 private:
  std::ostream& out_;
  std::vector<TraceColumn> columns_;
};

template <class Sink>
void visit_trace_robot(const Simulation& sim, Sink& sink) {
  const int n = sim.robot_spec().robot.n;
  const ModeState& m = sim.mode();
  const State& s = sim.state();
  const Kinematics& k = sim.kinematics();
  const Controls& u = sim.controls();
  sink.letter(mode_char(m.mode));
  sink.letter(mode_char(m.from));
  sink.letter(mode_char(m.to));
  sink.number(s.x);
  sink.number(s.y);
  sink.number(s.theta);
  for (int i = 0; i < n; ++i) sink.number(s.q[i]);
  sink.number(k.p_e.x());
  sink.number(k.p_e.y());
  sink.number(sim.reference().p.x());
  sink.number(sim.reference().p.y());
  sink.number(u.u_v);
  sink.number(u.u_w);
  for (int i = 0; i < n; ++i) sink.number(u.u_q[i]);
  sink.number(k.jpinv());
  sink.number(k.d_feas);
  sink.number(k.align);
  sink.number(sim.path_s());
}

template <class Sink>
void visit_trace_row(const Run& run, Sink& sink) {
  sink.number(run.time());
  if (run.transport()) {
    sink.number(run.path_s());
    sink.number(run.path_rate());
    const Pose2 ref = run.reference_pose();
    const Pose2 fit = run.fitted_pose();
    sink.number(ref.p.x());
    sink.number(ref.p.y());
    sink.number(ref.phi);
    sink.number(fit.p.x());
    sink.number(fit.p.y());
    sink.number(fit.phi);
  }
  for (int i = 0; i < run.num_robots(); ++i) visit_trace_robot(run.robot(i), sink);
}

}  // namespace mm

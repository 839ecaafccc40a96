#include "core/sim/trace_writer.hpp"

#include <string>

#include "core/util/number_text.hpp"

namespace mm {

TraceWriter::TraceWriter(std::ostream& out, const RunSpec& spec) : out_(out), spec_(&spec) {}

void TraceWriter::write_header() {
  out_ << "t";
  if (spec_->cooperative()) out_ << ",s,rate,obj_ref_x,obj_ref_y,obj_ref_phi,obj_x,obj_y,obj_phi";
  if (spec_->num_robots() == 1) {
    header_columns("", spec_->robots.front().robot.n);
  } else {
    for (int i = 0; i < spec_->num_robots(); ++i) {
      std::string prefix = "r";  // appended: GCC 12 warns falsely about "r" + std::string
      header_columns(prefix.append(std::to_string(i)).append(1, '.'),
                     spec_->robots[static_cast<std::size_t>(i)].robot.n);
    }
  }
  out_ << '\n';
}

void TraceWriter::header_columns(std::string_view p, int n) {
  out_ << ',' << p << "mode," << p << "from," << p << "to," << p << "x," << p << "y," << p << "theta";
  for (int i = 1; i <= n; ++i) out_ << ',' << p << 'q' << i;
  out_ << ',' << p << "ee_x," << p << "ee_y," << p << "ref_x," << p << "ref_y," << p << "u_v," << p << "u_w";
  for (int i = 1; i <= n; ++i) out_ << ',' << p << "u_q" << i;
  out_ << ',' << p << "jpinv," << p << "d_feas," << p << "align," << p << "s";
}

void TraceWriter::num(double v) {
  char buf[32];
  const std::size_t n = write_number(buf, v, NumberStyle::Digits10);
  out_.put(',');
  out_.write(buf, static_cast<std::streamsize>(n));
}

void TraceWriter::write_row(const Run& run) {
  char buf[32];
  out_.write(buf, static_cast<std::streamsize>(write_number(buf, run.time(), NumberStyle::Digits10)));
  if (run.transport()) {
    num(run.path_s());
    num(run.path_rate());
    const Pose2 ref = run.reference_pose();
    const Pose2 fit = run.fitted_pose();
    num(ref.p.x());
    num(ref.p.y());
    num(ref.phi);
    num(fit.p.x());
    num(fit.p.y());
    num(fit.phi);
  }
  for (int i = 0; i < run.num_robots(); ++i) robot_fields(run.robot(i));
  out_.put('\n');
}

void TraceWriter::robot_fields(const Simulation& sim) {
  const int n = sim.scenario().robot.n;
  const ModeState& m = sim.mode();
  const State& s = sim.state();
  const Kinematics& k = sim.kinematics();
  const Controls& u = sim.controls();
  out_ << ',' << mode_char(m.mode) << ',' << mode_char(m.from) << ',' << mode_char(m.to);
  num(s.x);
  num(s.y);
  num(s.theta);
  for (int i = 0; i < n; ++i) num(s.q[i]);
  num(k.p_e.x());
  num(k.p_e.y());
  num(sim.reference().p.x());
  num(sim.reference().p.y());
  num(u.u_v);
  num(u.u_w);
  for (int i = 0; i < n; ++i) num(u.u_q[i]);
  num(k.jpinv());
  num(k.d_feas);
  num(k.align);
  num(sim.path_s());
}

}  // namespace mm

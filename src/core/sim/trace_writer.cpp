#include "core/sim/trace_writer.hpp"
#include "core/util/number_text.hpp"

#include <charconv>
#include <string>

namespace mm {

TraceWriter::TraceWriter(std::ostream& out, int n_joints) : out_(out), n_(n_joints) {}

void TraceWriter::write_header() {
  out_ << "t";
  write_header_columns("");
  out_ << "\n";
}

void TraceWriter::write_header_columns(std::string_view p) {
  out_ << ',' << p << "mode," << p << "from," << p << "to," << p << "x," << p << "y," << p << "theta";
  for (int i = 1; i <= n_; ++i) out_ << ',' << p << 'q' << i;
  out_ << ',' << p << "ee_x," << p << "ee_y," << p << "ref_x," << p << "ref_y," << p << "u_v," << p << "u_w";
  for (int i = 1; i <= n_; ++i) out_ << ',' << p << "u_q" << i;
  out_ << ',' << p << "jpinv," << p << "d_feas," << p << "align," << p << "s";
}

void TraceWriter::num(double v) {
  char buf[32];
  const std::size_t n = write_number(buf, v, NumberStyle::Digits10);
  out_.put(',');
  out_.write(buf, static_cast<std::streamsize>(n));
}

void TraceWriter::write_row(const Simulation& sim) {
  char buf[32];
  out_.write(buf, static_cast<std::streamsize>(write_number(buf, sim.time(), NumberStyle::Digits10)));
  write_fields(sim);
  out_.put('\n');
}

void TraceWriter::write_fields(const Simulation& sim) {
  const ModeState& m = sim.mode();
  const State& s = sim.state();
  const Kinematics& k = sim.kinematics();
  const Controls& u = sim.controls();
  out_ << ',' << mode_char(m.mode) << ',' << mode_char(m.from) << ',' << mode_char(m.to);
  num(s.x);
  num(s.y);
  num(s.theta);
  for (int i = 0; i < n_; ++i) num(s.q[i]);
  num(k.p_e.x());
  num(k.p_e.y());
  num(sim.reference().p.x());
  num(sim.reference().p.y());
  num(u.u_v);
  num(u.u_w);
  for (int i = 0; i < n_; ++i) num(u.u_q[i]);
  num(k.jpinv());
  num(k.d_feas);
  num(k.align);
  num(sim.path_s());
}

}  // namespace mm

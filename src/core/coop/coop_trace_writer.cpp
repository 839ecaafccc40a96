#include "core/coop/coop_trace_writer.hpp"
#include "core/util/number_text.hpp"

#include <charconv>

namespace mm {

CoopTraceWriter::CoopTraceWriter(std::ostream& out, const CoopScenario& scenario) : out_(out) {
  for (const CoopRobot& r : scenario.robots) robots_.emplace_back(out, r.scenario.robot.n);
}

void CoopTraceWriter::write_header() {
  out_ << "t,s,rate,obj_ref_x,obj_ref_y,obj_ref_phi,obj_x,obj_y,obj_phi";
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    std::string prefix = "r";  // appended: GCC 12 warns falsely about "r" + std::string
    robots_[i].write_header_columns(prefix.append(std::to_string(i)).append(1, '.'));
  }
  out_ << '\n';
}

void CoopTraceWriter::num(double v) {
  char buf[32];
  const std::size_t n = write_number(buf, v, NumberStyle::Digits10);
  out_.put(',');
  out_.write(buf, static_cast<std::streamsize>(n));
}

void CoopTraceWriter::write_row(const CoopSimulation& sim) {
  char buf[32];
  out_.write(buf, static_cast<std::streamsize>(write_number(buf, sim.time(), NumberStyle::Digits10)));
  num(sim.path_s());
  num(sim.path_rate());
  const Pose2 ref = sim.reference_pose();
  const Pose2 fit = sim.fitted_pose();
  num(ref.p.x());
  num(ref.p.y());
  num(ref.phi);
  num(fit.p.x());
  num(fit.p.y());
  num(fit.phi);
  for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].write_fields(sim.robot(static_cast<int>(i)));
  out_.put('\n');
}

}  // namespace mm

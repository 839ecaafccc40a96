#include "core/sim/trace_writer.hpp"

#include "core/util/number_text.hpp"

namespace mm {

namespace {

void robot_columns(std::vector<TraceColumn>& out, std::string_view p, int n) {
  // Appended piece by piece: GCC 12 warns falsely about "literal" + std::string.
  const auto add = [&](std::string_view name, int index = 0, bool letter = false) {
    std::string c(p);
    c.append(name);
    if (index > 0) c.append(std::to_string(index));
    out.push_back({c, letter});
  };
  for (const char* name : {"mode", "from", "to"}) add(name, 0, true);
  for (const char* name : {"x", "y", "theta"}) add(name);
  for (int i = 1; i <= n; ++i) add("q", i);
  for (const char* name : {"ee_x", "ee_y", "ref_x", "ref_y", "u_v", "u_w"}) add(name);
  for (int i = 1; i <= n; ++i) add("u_q", i);
  for (const char* name : {"jpinv", "d_feas", "align", "s"}) add(name);
}

// Writes a row as CSV: the fields comma-separated, numbers with 10
// significant digits.
struct CsvSink {
  std::ostream& out;
  bool first = true;
  void separator() {
    if (!first) out.put(',');
    first = false;
  }
  void number(double v) {
    char buf[32];
    const std::size_t n = write_number(buf, v, NumberStyle::Digits10);
    separator();
    out.write(buf, static_cast<std::streamsize>(n));
  }
  void letter(char c) {
    separator();
    out.put(c);
  }
};

}  // namespace

std::string robot_column_prefix(int i) {
  std::string prefix = "r";  // appended: GCC 12 warns falsely about "r" + std::string
  return prefix.append(std::to_string(i)).append(1, '.');
}

std::vector<TraceColumn> trace_columns(const RunSpec& spec) {
  std::vector<TraceColumn> out = {{"t"}};
  if (spec.cooperative()) {
    for (const char* name : {"s", "rate", "obj_ref_x", "obj_ref_y", "obj_ref_phi", "obj_x", "obj_y", "obj_phi"}) {
      out.push_back({name});
    }
  }
  if (spec.num_robots() == 1) {
    robot_columns(out, "", spec.robots.front().robot.n);
  } else {
    for (int i = 0; i < spec.num_robots(); ++i) {
      robot_columns(out, robot_column_prefix(i), spec.robots[static_cast<std::size_t>(i)].robot.n);
    }
  }
  return out;
}

TraceWriter::TraceWriter(std::ostream& out, const RunSpec& spec) : out_(out), columns_(trace_columns(spec)) {}

void TraceWriter::write_header() {
  bool first = true;
  for (const TraceColumn& c : columns_) {
    if (!first) out_.put(',');
    first = false;
    out_ << c.name;
  }
  out_ << '\n';
}

void TraceWriter::write_row(const Run& run) {
  CsvSink sink{out_};
  visit_trace_row(run, sink);
  out_.put('\n');
}

}  // namespace mm

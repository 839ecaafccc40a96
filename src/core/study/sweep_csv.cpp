#include "core/study/sweep_csv.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/number_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace mm::study {

namespace {

std::string num10(double v) { return number_text(v, NumberStyle::Digits10); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    // One row is one line, whatever the message holds.
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

// One robot alone: its results. Every robot of a transport: the same, but
// for converged, t_converged, final_error and steps, which are the run's.
constexpr const char* kResultColumns[] = {
    "converged",   "t_converged", "final_error",     "intervals_e", "intervals_m", "intervals_p",  "intervals_t",
    "max_jpinv_e", "min_d_feas",  "max_ee_drift_mp", "viol_rho",    "viol_eps_e",  "viol_ee_hold", "steps"};
constexpr const char* kRobotColumns[] = {"intervals_e", "intervals_m", "intervals_p",     "intervals_t",
                                         "max_jpinv_e", "min_d_feas",  "max_ee_drift_mp", "viol_rho",
                                         "viol_eps_e",  "viol_ee_hold"};
constexpr Guarantee kFlagged[] = {Guarantee::Rho, Guarantee::EpsE, Guarantee::EeHold};

// Appends ",field" (in place: GCC 12 warns falsely on "," + std::string).
void add(std::string& row, const std::string& field) {
  row += ',';
  row += field;
}

std::string bit(bool v) { return v ? "1" : "0"; }

// The column prefix of robot i in a transport, as in the trace: "r0.".
std::string robot_prefix(std::size_t i) { return robot_column_prefix(static_cast<int>(i)); }

// intervals_e .. viol_ee_hold of one robot.
void add_robot_results(std::string& row, const RobotSummary& s) {
  for (const int count : s.intervals) add(row, std::to_string(count));
  add(row, num10(s.max_jpinv_e));
  add(row, num10(s.min_d_feas));
  add(row, num10(s.max_ee_drift_mp));
  for (const Guarantee g : kFlagged) add(row, bit(broke(s, g)));
}

std::size_t column_count(const CsvLayout& layout) { return split_csv(csv_header(layout)).size(); }

}  // namespace

CsvLayout csv_layout(const std::vector<std::string>& vary_keys, const RunSpec& base) {
  CsvLayout layout;
  layout.vary_keys = vary_keys;
  for (const RobotSpec& s : base.robots) layout.joints.push_back(s.robot.n);
  layout.transport = base.cooperative();
  return layout;
}

std::string csv_header(const CsvLayout& layout) {
  std::string h = "index,status";
  for (const std::string& k : layout.vary_keys) add(h, k);
  if (!layout.transport) {
    for (int i = 1; i <= layout.joints.front(); ++i) add(h, "q0_" + std::to_string(i));
    for (const char* c : {"theta0", "target_x", "target_y"}) add(h, c);
    for (const char* c : kResultColumns) add(h, c);
  } else {
    for (std::size_t r = 0; r < layout.joints.size(); ++r) {
      const std::string p = robot_prefix(r);
      for (int i = 1; i <= layout.joints[r]; ++i) add(h, p + "q0_" + std::to_string(i));
      for (const char* c : {"theta0", "x0", "y0"}) add(h, p + c);
    }
    for (const char* c : {"converged", "t_converged", "final_error"}) add(h, c);
    for (std::size_t r = 0; r < layout.joints.size(); ++r) {
      for (const char* c : kRobotColumns) add(h, robot_prefix(r) + c);
    }
    for (const char* c :
         {"viol_rho", "viol_eps_e", "viol_ee_hold", "path_s", "max_grasp_stretch", "max_object_error", "steps"})
      add(h, c);
  }
  add(h, "wall_s");
  add(h, "reason");
  return h;
}

std::string csv_row(const SampleResult& r, const CsvLayout& layout) {
  std::string row = std::to_string(r.index);
  add(row, r.rejected ? "rejected" : r.finite ? "ok" : "nonfinite");
  for (std::size_t i = 0; i < layout.vary_keys.size(); ++i) add(row, exact_number(r.vary_values[i]));
  if (r.rejected) {
    // Nothing was run: the drawn state and the results stay empty.
    row.append(column_count(layout) - 3 - layout.vary_keys.size(), ',');
    add(row, quoted(r.reason));
    return row;
  }
  const RunSummary& s = r.summary;
  if (!layout.transport) {
    const RobotDraw& d = r.robots.front();
    const RobotSummary& o = s.robots.front();
    for (int i = 0; i < d.n; ++i) add(row, exact_number(d.q0[i]));
    add(row, exact_number(d.theta0));
    add(row, exact_number(d.target.x()));
    add(row, exact_number(d.target.y()));
    add(row, bit(o.converged));
    add(row, num10(o.t_converged));
    add(row, num10(o.final_error));
    add_robot_results(row, o);
    add(row, std::to_string(o.steps));
  } else {
    for (const RobotDraw& d : r.robots) {
      for (int i = 0; i < d.n; ++i) add(row, exact_number(d.q0[i]));
      add(row, exact_number(d.theta0));
      add(row, exact_number(d.platform.x()));
      add(row, exact_number(d.platform.y()));
    }
    add(row, bit(s.converged));
    add(row, num10(s.t_converged));
    add(row, num10(s.final_error));
    for (const RobotSummary& o : s.robots) add_robot_results(row, o);
    for (const Guarantee g : kFlagged) add(row, bit(broke(s, g)));
    const TransportSummary& t = *s.transport;
    add(row, num10(t.path_s));
    add(row, num10(t.max_grasp_stretch));
    add(row, num10(t.max_object_error));
    add(row, std::to_string(s.steps));
  }
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.6f", s.wall_s);
  add(row, wall);
  add(row, "");
  return row;
}

std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::string shard_line(long shard, long count, long first, long last) {
  return "# shard: " + std::to_string(shard) + "/" + std::to_string(count) + " rows [" + std::to_string(first) + ", " +
         std::to_string(last) + ")";
}

RowDigest digest_row(const std::vector<std::string>& header, const std::vector<std::string>& fields) {
  if (fields.size() != header.size()) {
    throw std::invalid_argument(std::to_string(fields.size()) + " fields, the header has " +
                                std::to_string(header.size()));
  }
  const auto field = [&](const char* name) -> const std::string& {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return fields[i];
    }
    throw std::invalid_argument(std::string("no column '") + name + "'");
  };
  const auto number = [&](const char* name) {
    const std::string& f = field(name);
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (f.empty() || *end != '\0') throw std::invalid_argument(std::string("bad ") + name + " '" + f + "'");
    return v;
  };
  RowDigest d;
  const std::string& index = field("index");
  char* end = nullptr;
  d.index = std::strtol(index.c_str(), &end, 10);
  if (index.empty() || *end != '\0' || d.index < 0) throw std::invalid_argument("bad index '" + index + "'");
  d.status = field("status");
  d.reason = field("reason");
  if (d.status == "rejected") return d;
  if (d.status != "ok" && d.status != "nonfinite") throw std::invalid_argument("bad status '" + d.status + "'");
  d.converged = number("converged") != 0;
  d.t_converged = number("t_converged");
  d.final_error = number("final_error");
  d.viol_rho = number("viol_rho") != 0;
  d.viol_eps_e = number("viol_eps_e") != 0;
  d.viol_ee_hold = number("viol_ee_hold") != 0;
  return d;
}

}  // namespace mm::study

#include "core/study/sweep_csv.hpp"
#include "core/sim/result_fields.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/number_text.hpp"

#include <cmath>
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

// Appends ",field" (in place: GCC 12 warns falsely on "," + std::string).
void add(std::string& row, const std::string& field) {
  row += ',';
  row += field;
}

// The column prefix of robot i in a transport, as in the trace: "r0.".
std::string robot_prefix(std::size_t i) { return robot_column_prefix(static_cast<int>(i)); }

// A column's name and what it holds (csv_column_types).
struct Column {
  std::string name;
  const char* type;  // "int", "text" or "float"
};
using Columns = std::vector<Column>;

// The result columns of the fields written to `output` (core/sim/result_fields.hpp).
template <class S>
void add_columns(Columns& h, std::span<const ResultField<S>> fields, unsigned output, const std::string& prefix) {
  for (const ResultField<S>& f : fields) {
    if (!(f.outputs & output)) continue;
    for (const std::string& c : result_columns(f.name, f.kind)) {
      h.push_back({prefix + c, f.kind == ResultKind::Label ? "text" : "float"});
    }
  }
}

// A field's values in the CSV: flags 1 or 0, counts whole, reals with 10
// significant digits.
template <class S>
void add_values(std::string& row, const ResultField<S>& f, const S& s) {
  const auto one = [&](int slot) {
    const double v = f.read(s, slot);
    switch (f.kind) {
      case ResultKind::Flag:
      case ResultKind::PerGuarantee:
        return std::string(v != 0 ? "1" : "0");
      case ResultKind::Count:
      case ResultKind::PerMode:
        return std::to_string(static_cast<long>(v));
      case ResultKind::Label:
        return label_text(f, s);
      default:
        return num10(v);
    }
  };
  if (f.kind == ResultKind::PerMode) {
    for (int m = 0; m < kModeCount; ++m) add(row, one(m));
  } else if (f.kind == ResultKind::PerGuarantee) {
    for (const GuaranteeInfo& g : kGuaranteeTable) {
      if (g.column) add(row, one(static_cast<int>(g.guarantee)));
    }
  } else {
    add(row, one(0));
  }
}

void add_robot_values(std::string& row, const RobotSummary& s, unsigned output) {
  for (const RobotResultField& f : robot_result_fields()) {
    if (f.outputs & output) add_values(row, f, s);
  }
}

}  // namespace

CsvLayout csv_layout(const std::vector<std::string>& vary_keys, const RunSpec& base, const std::string& compare_key) {
  CsvLayout layout;
  layout.vary_keys = vary_keys;
  layout.compare_key = compare_key;
  for (const RobotSpec& s : base.robots) layout.joints.push_back(s.robot.n);
  layout.transport = base.cooperative();
  return layout;
}

namespace {

// Every column of a sweep's results, in order (docs/headless.md, "Columns").
Columns csv_columns(const CsvLayout& layout) {
  Columns h = {{"index", "int"}};
  if (!layout.compare_key.empty()) {
    h.push_back({"sample", "int"});
    h.push_back({layout.compare_key, "text"});
  }
  h.push_back({"status", "text"});
  const auto drawn = [&](const std::string& name) { h.push_back({name, "float"}); };
  for (const std::string& k : layout.vary_keys) drawn(k);
  if (!layout.transport) {
    for (int i = 1; i <= layout.joints.front(); ++i) drawn("q0_" + std::to_string(i));
    for (const char* c : {"theta0", "target_x", "target_y"}) drawn(c);
    add_columns(h, robot_result_fields(), kCsv, "");
  } else {
    for (std::size_t r = 0; r < layout.joints.size(); ++r) {
      const std::string p = robot_prefix(r);
      for (int i = 1; i <= layout.joints[r]; ++i) drawn(p + "q0_" + std::to_string(i));
      for (const char* c : {"theta0", "x0", "y0"}) drawn(p + c);
    }
    for (const RunResultField& f : run_result_fields()) {
      if (!(f.outputs & kCsv)) continue;
      if (f.kind != ResultKind::Robots) {
        add_columns(h, std::span<const RunResultField>(&f, 1), kCsv, "");
        continue;
      }
      for (std::size_t r = 0; r < layout.joints.size(); ++r) {
        add_columns(h, robot_result_fields(), kCsvEach, robot_prefix(r));
      }
    }
  }
  h.push_back({"reason", "text"});
  return h;
}

}  // namespace

std::string csv_header(const CsvLayout& layout) {
  std::string h;
  for (const Column& c : csv_columns(layout)) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

std::vector<std::string> csv_column_types(const CsvLayout& layout) {
  std::vector<std::string> types;
  for (const Column& c : csv_columns(layout)) types.emplace_back(c.type);
  return types;
}

std::string csv_row(const SampleResult& r, const CsvLayout& layout) {
  std::string row = std::to_string(r.index);
  const std::size_t compare_columns = layout.compare_key.empty() ? 0 : 2;
  if (compare_columns > 0) {
    add(row, std::to_string(r.sample));
    add(row, quoted(r.compare_value));
  }
  add(row, r.rejected ? "rejected" : r.finite ? "ok" : "nonfinite");
  for (std::size_t i = 0; i < layout.vary_keys.size(); ++i) add(row, exact_number(r.vary_values[i]));
  if (r.rejected) {
    // Nothing was run: the drawn state and the results stay empty.
    row.append(csv_columns(layout).size() - 3 - compare_columns - layout.vary_keys.size(), ',');
    add(row, quoted(r.reason));
    return row;
  }
  const RunSummary& s = r.summary;
  if (!layout.transport) {
    const RobotDraw& d = r.robots.front();
    RobotSummary o = s.robots.front();
    o.wall_s = s.wall_s;  // the sample's, as in a single robot's summary
    for (int i = 0; i < d.n; ++i) add(row, exact_number(d.q0[i]));
    add(row, exact_number(d.theta0));
    add(row, exact_number(d.target.x()));
    add(row, exact_number(d.target.y()));
    add_robot_values(row, o, kCsv);
  } else {
    for (const RobotDraw& d : r.robots) {
      for (int i = 0; i < d.n; ++i) add(row, exact_number(d.q0[i]));
      add(row, exact_number(d.theta0));
      add(row, exact_number(d.platform.x()));
      add(row, exact_number(d.platform.y()));
    }
    for (const RunResultField& f : run_result_fields()) {
      if (!(f.outputs & kCsv)) continue;
      if (f.kind != ResultKind::Robots) {
        add_values(row, f, s);
        continue;
      }
      for (const RobotSummary& o : s.robots) add_robot_values(row, o, kCsvEach);
    }
  }
  add(row, "");
  return row;
}

std::string compare_column(const std::vector<std::string>& header) {
  return header.size() > 2 && header[1] == "sample" ? header[2] : std::string();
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

RowDigest digest_row(const std::vector<std::string>& header, const std::vector<std::string>& fields,
                     const std::string& compare_key) {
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
  d.sample = d.index;
  if (!compare_key.empty()) {
    const std::string& sample = field("sample");
    d.sample = std::strtol(sample.c_str(), &end, 10);
    if (sample.empty() || *end != '\0' || d.sample < 0) throw std::invalid_argument("bad sample '" + sample + "'");
    d.compare_value = field(compare_key.c_str());
  }
  d.status = field("status");
  d.reason = field("reason");
  if (d.status == "rejected") return d;
  if (d.status != "ok" && d.status != "nonfinite") throw std::invalid_argument("bad status '" + d.status + "'");
  d.converged = number("converged") != 0;
  d.t_converged = number("t_converged");
  d.final_error = number("final_error");
  for (const GuaranteeInfo& g : kGuaranteeTable) {
    if (g.column)
      d.broke[static_cast<int>(g.guarantee)] = number((std::string(kViolationFlags) + "_" + g.column).c_str()) != 0;
  }
  return d;
}

}  // namespace mm::study

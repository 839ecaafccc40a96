#include "core/sim/summary_format.hpp"
#include "core/sim/result_fields.hpp"
#include "core/util/number_text.hpp"

#include <cmath>
#include <sstream>
#include <type_traits>

namespace mm {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return number_text(v, NumberStyle::Digits10);
}

namespace {

std::string text6(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

std::string count_text(double v) { return std::to_string(static_cast<long>(v)); }

// Each broken guarantee: {"guarantee": NAME, "t_first": T, "worst": V, "steps": N}.
std::string breaches_json(const RobotSummary& s) {
  std::string o = "[";
  bool first = true;
  for (const GuaranteeInfo& g : kGuaranteeTable) {
    const Breach& b = s.broken[static_cast<int>(g.guarantee)];
    if (b.steps == 0) continue;
    o += (first ? "" : ", ");
    o += "{\"guarantee\": \"" + std::string(g.name) + "\", \"t_first\": " + json_number(b.t_first) +
         ", \"worst\": " + json_number(b.worst) + ", \"steps\": " + std::to_string(b.steps) + "}";
    first = false;
  }
  return o + "]";
}

// "PREFIX NAME: first at t = T s, worst W, N steps\n" for each broken guarantee.
std::string breach_lines(const RobotSummary& s, const char* prefix) {
  std::string o;
  for (const GuaranteeInfo& g : kGuaranteeTable) {
    const Breach& b = s.broken[static_cast<int>(g.guarantee)];
    if (b.steps == 0) continue;
    o += std::string(prefix) + g.name + ": first at t = " + text6(b.t_first) + " s, worst " + text6(b.worst) + ", " +
         std::to_string(b.steps) + " steps\n";
  }
  return o;
}

template <class S>
bool present(const ResultField<S>& f, const S& s) {
  if constexpr (std::is_same_v<S, RunSummary>) {
    if (f.scope == ResultScope::Transport) return s.transport.has_value();
  }
  return true;
}

// A field's value in the JSON summary (not for Breaches and Robots).
template <class S>
std::string json_value(const ResultField<S>& f, const S& s) {
  switch (f.kind) {
    case ResultKind::Flag:
      return f.read(s, 0) != 0 ? "true" : "false";
    case ResultKind::Count:
      return count_text(f.read(s, 0));
    case ResultKind::Label: {
      std::string o(1, '"');  // the names hold no '"' or '\\' (appended: GCC 12 warns falsely on "x" + string)
      o += label_text(f, s);
      return o += '"';
    }
    case ResultKind::PerMode: {
      std::string o = "{";
      for (int m = 0; m < kModeCount; ++m) {
        o += (m ? ", \"" : "\"") + std::string(1, kModeTable[m].letter) + "\": " + count_text(f.read(s, m));
      }
      return o + "}";
    }
    default:
      return json_number(f.read(s, 0));
  }
}

// A field's value in a text summary's "{}".
template <class S>
std::string text_value(const ResultField<S>& f, const S& s) {
  switch (f.kind) {
    case ResultKind::Flag:
      return f.read(s, 0) != 0 ? "yes" : "no";
    case ResultKind::Count:
      return count_text(f.read(s, 0));
    case ResultKind::Label:
      return label_text(f, s);
    case ResultKind::PerMode: {
      std::string o;
      for (int m = 0; m < kModeCount; ++m) {
        o += (m ? ", " : "") + std::string(1, kModeTable[m].letter) + " " + count_text(f.read(s, m));
      }
      return o;
    }
    default:
      return text6(f.read(s, 0));
  }
}

std::string fill(const char* pattern, const std::string& value) {
  std::string out = pattern;
  const std::size_t at = out.find("{}");
  return out.replace(at, 2, value) + "\n";
}

template <class S>
std::string json_fields(const S& s, std::span<const ResultField<S>> fields) {
  std::string o;
  for (const ResultField<S>& f : fields) {
    if (!(f.outputs & kJson) || f.kind == ResultKind::Robots || !present(f, s)) continue;
    o += (o.empty() ? "\"" : ", \"") + std::string(f.name) + "\": ";
    if constexpr (std::is_same_v<S, RobotSummary>) {
      if (f.kind == ResultKind::Breaches) {
        o += breaches_json(s);
        continue;
      }
    }
    o += json_value(f, s);
  }
  return o;
}

template <class S>
std::string text_fields(const S& s, std::span<const ResultField<S>> fields) {
  std::string o;
  for (const ResultField<S>& f : fields) {
    if (!present(f, s)) continue;
    if constexpr (std::is_same_v<S, RobotSummary>) {
      if (f.kind == ResultKind::Breaches) {
        o += breach_lines(s, "broken           ");
        continue;
      }
    }
    if (f.line) {
      o += f.line(s);
    } else if (f.text) {
      o += fill(f.text, text_value(f, s));
    }
  }
  return o;
}

// A robot's block in a multi-robot text summary: its block lines, then its
// broken guarantees.
std::string robot_block(const RobotSummary& s) {
  std::string o;
  for (const RobotResultField& f : robot_result_fields()) {
    if (f.block) o += fill(f.block, text_value(f, s));
  }
  return o + breach_lines(s, "  broken         ");
}

// A single-robot run's summary is its robot's, with the run's wall time.
bool single(const RunSummary& s) { return s.robots.size() == 1 && !s.transport; }
RobotSummary only_robot(const RunSummary& s) {
  RobotSummary r = s.robots.front();
  r.wall_s = s.wall_s;
  return r;
}

}  // namespace

// (Appended in place: GCC 12 warns falsely on "{" + std::string.)
std::string progress_text(const RobotSummary& s) {
  std::string o = "e-m cycles " + std::to_string(s.cycles);
  if (s.cycles > 0) o += ", " + text6(s.progress_per_e) + " m per cycle";
  if (s.cycles >= 3) o += s.assist_possible ? " (inchworm: platform assist would carry the arm)" : " (inchworm)";
  return o;
}

std::string robot_summary_json(const RobotSummary& s) {
  std::string o(1, '{');
  o += json_fields(s, robot_result_fields());
  return o += '}';
}

std::string robot_summary_text(const RobotSummary& s) { return text_fields(s, robot_result_fields()); }

std::string summary_json(const RunSummary& s) {
  if (single(s)) return robot_summary_json(only_robot(s));
  std::string o(1, '{');
  o += json_fields(s, run_result_fields());
  o += ", \"robots\": [";
  for (std::size_t i = 0; i < s.robots.size(); ++i) o += (i ? ", " : "") + robot_summary_json(s.robots[i]);
  return o + "]}";
}

std::string summary_text(const RunSummary& s) {
  if (single(s)) return robot_summary_text(only_robot(s));
  std::string o = text_fields(s, run_result_fields());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    o += "robot " + std::to_string(i) + ":\n" + robot_block(s.robots[i]);
  }
  return o;
}

}  // namespace mm

// A run's summary as JSON (one object) or as human-readable text. One
// robot without a transport gives the single-robot summary, unchanged since
// before runs had N robots; otherwise the run's results come first and each
// robot's summary follows ("robots" in JSON, one block each in text).
#pragma once

#include <string>

#include "core/sim/robot_monitor.hpp"
#include "core/sim/run_monitor.hpp"

namespace mm {

std::string summary_json(const RunSummary& s);
std::string summary_text(const RunSummary& s);

// One robot's summary (the whole summary of a single-robot run).
std::string robot_summary_json(const RobotSummary& s);
std::string robot_summary_text(const RobotSummary& s);

// The run so far in one line, as the window's panel shows it live:
// "e-m cycles 21, 0.13 m per cycle (inchworm)".
std::string progress_text(const RobotSummary& s);

// A number for JSON, 10 significant digits; null for inf and NaN, which
// JSON cannot hold.
std::string json_number(double v);

}  // namespace mm

// RunSummary as JSON (one object) or as human-readable text.
#pragma once

#include <string>

#include "core/sim/run_monitor.hpp"

namespace mm {

std::string summary_json(const RunSummary& s);
std::string summary_text(const RunSummary& s);

// A number for JSON, 10 significant digits; null for inf and NaN, which
// JSON cannot hold.
std::string json_number(double v);

}  // namespace mm

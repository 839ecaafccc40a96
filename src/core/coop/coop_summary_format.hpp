// CoopSummary as JSON (one object, the robots' single-robot summaries in
// "robots") or as human-readable text.
#pragma once

#include <string>

#include "core/coop/coop_monitor.hpp"

namespace mm {

std::string coop_summary_json(const CoopSummary& s);
std::string coop_summary_text(const CoopSummary& s);

}  // namespace mm

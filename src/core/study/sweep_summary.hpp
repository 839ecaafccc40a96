// The sweep's closing summary (stderr): success rate, percentiles of the
// time to target, the violation counts and the worst samples by index.
#pragma once

#include <string>
#include <vector>

#include "core/study/sweep_csv.hpp"

namespace mm::study {

// Nearest-rank percentile (p in (0, 100]) of sorted values; NaN if empty.
double percentile(const std::vector<double>& sorted, double p);

// rows in any order; `worst`: how many indices each list names at most.
std::string sweep_summary_text(const std::vector<RowDigest>& rows, int worst = 5);

}  // namespace mm::study

// Two settings compared on the same samples (sweep --compare,
// sweep-compare, mmsim.compare): rows paired by their drawn sample, how
// often each side converged and was the faster, the median paired
// difference of t_converged with a bootstrap 95% interval, and each side's
// violations. A difference is B - A [s]: negative when B is faster.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/robot_monitor.hpp"
#include "core/study/sweep_csv.hpp"

namespace mm::study {

struct PairedSide {
  std::string label;  // "controller.rho_switch = 3.5", or a file name
  long rows = 0;      // of this side, paired or not
  long rejected = 0;
  long converged = 0;                         // over the pairs
  long faster = 0;                            // pairs it won (see compare_paired)
  std::array<long, kGuaranteeCount> broke{};  // rows that broke each guarantee
};

struct PairedComparison {
  PairedSide a, b;
  long pairs = 0;                        // samples that ran (not rejected) on both sides
  long ties = 0;                         // pairs neither won
  long both_converged = 0;               // pairs where both converged: the differences
  std::vector<double> differences;       // t_converged B - A [s] of those pairs, by sample
  std::vector<double> times_a, times_b;  // each side's t_converged [s] where it converged, over the pairs
  double median = 0.0;                   // of the differences [s]; NaN when there are none
  double low = 0.0, high = 0.0;          // its bootstrap 95% percentile interval [s]
  int resamples = 0;
};

// Rows of each side in any order; a sample missing on a side, or rejected
// there, is not paired. A side wins a pair when it converged and the other
// did not, or both did and it was sooner. The interval: `resamples` draws
// with replacement from the differences, each draw's median, their 2.5th
// and 97.5th percentiles; the draws come from (seed, 0) as a sample's do
// (sample_draw.hpp), so the same rows give the same interval everywhere.
PairedComparison compare_paired(const std::vector<RowDigest>& a, const std::vector<RowDigest>& b,
                                std::uint64_t seed = 1, int resamples = 2000);

// The comparison as the lines the CLI prints.
std::string paired_text(const PairedComparison& c);

}  // namespace mm::study

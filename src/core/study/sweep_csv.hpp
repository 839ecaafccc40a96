// The sweep's results file: two comment lines (the sweep's identity and the
// shard), a header, then one row per sample in index order. Columns in the
// README ("mmsim-headless sweep").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/study/sample_run.hpp"

namespace mm::study {

// vary_keys: the --vary keys in order; n: the robot's joints.
std::string csv_header(const std::vector<std::string>& vary_keys, int n);
// One line without its '\n'. Drawn values read back exactly; results have
// 10 significant digits; the reason is quoted.
std::string csv_row(const SampleResult& r, int n_vary, int n);

// Splits one line into its fields (a field in double quotes may hold commas
// and "" for a quote).
std::vector<std::string> split_csv(std::string_view line);

// "# shard: I/M rows [first, last)"
std::string shard_line(long shard, long count, long first, long last);

// The fields of a row the summary needs, found by column name.
struct RowDigest {
  long index = 0;
  std::string status;  // ok, rejected or nonfinite
  bool converged = false;
  double t_converged = 0.0, final_error = 0.0;
  bool viol_rho = false, viol_eps_e = false, viol_ee_hold = false;
  std::string reason;
};
// Throws std::invalid_argument when a column is missing or a field is malformed.
RowDigest digest_row(const std::vector<std::string>& header, const std::vector<std::string>& fields);

}  // namespace mm::study

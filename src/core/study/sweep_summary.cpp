#include "core/study/sweep_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace mm::study {

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const size_t i = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(sorted.size())));
  return sorted[i - 1];
}

std::string sweep_summary_text(const std::vector<RowDigest>& rows, int worst) {
  std::vector<RowDigest> by_index = rows;
  std::sort(by_index.begin(), by_index.end(), [](const RowDigest& a, const RowDigest& b) { return a.index < b.index; });
  long run = 0, converged = 0, rejected = 0, nonfinite = 0;
  std::array<long, kGuaranteeCount> broken{};  // samples that broke each guarantee
  std::vector<double> times;
  std::vector<const RowDigest*> failed, slow;
  for (const RowDigest& r : by_index) {
    if (r.status == "rejected") {
      ++rejected;
      continue;
    }
    ++run;
    nonfinite += r.status == "nonfinite";
    for (int g = 0; g < kGuaranteeCount; ++g)
      broken[static_cast<std::size_t>(g)] += r.broke[static_cast<std::size_t>(g)];
    if (r.converged) {
      ++converged;
      times.push_back(r.t_converged);
      slow.push_back(&r);
    } else {
      failed.push_back(&r);
    }
  }
  std::sort(times.begin(), times.end());
  // Worst first: the largest final error, the latest convergence.
  std::stable_sort(failed.begin(), failed.end(), [](const RowDigest* a, const RowDigest* b) {
    // NaN (a non-finite run) counts as the worst, and keeps the order strict.
    if (std::isnan(a->final_error) || std::isnan(b->final_error)) {
      return std::isnan(a->final_error) && !std::isnan(b->final_error);
    }
    return a->final_error > b->final_error;
  });
  std::stable_sort(slow.begin(), slow.end(),
                   [](const RowDigest* a, const RowDigest* b) { return a->t_converged > b->t_converged; });

  std::ostringstream o;
  o.precision(4);
  o << "sweep: " << by_index.size() << " samples, " << run << " run, " << rejected << " rejected\n";
  o << "converged        " << converged << " of " << run;
  if (run > 0) o << " (" << 100.0 * static_cast<double>(converged) / static_cast<double>(run) << "%)";
  o << "\n";
  if (!times.empty()) {
    o << "time to target   p50 " << percentile(times, 50) << " s, p90 " << percentile(times, 90) << " s, p99 "
      << percentile(times, 99) << " s, max " << times.back() << " s\n";
  }
  o << "violations      ";
  for (const GuaranteeInfo& g : kGuaranteeTable) {
    if (g.column) o << " " << g.breach << ": " << broken[static_cast<std::size_t>(g.guarantee)] << ",";
  }
  o << " non-finite: " << nonfinite << "\n";
  const auto list = [&](const char* title, const std::vector<const RowDigest*>& items, auto&& what) {
    if (items.empty()) return;
    o << title;
    for (size_t i = 0; i < items.size() && i < static_cast<size_t>(worst); ++i) {
      o << (i ? ", " : " ") << items[i]->index << " (" << what(*items[i]) << ")";
    }
    if (items.size() > static_cast<size_t>(worst)) o << ", ... " << items.size() << " in all";
    o << "\n";
  };
  list("not converged   ", failed, [](const RowDigest& r) {
    std::ostringstream e;
    e.precision(3);
    e << "error " << r.final_error << " m";
    return e.str();
  });
  list("slowest         ", slow, [](const RowDigest& r) {
    std::ostringstream e;
    e.precision(4);
    e << r.t_converged << " s";
    return e.str();
  });
  std::vector<const RowDigest*> broke, refused;
  for (const RowDigest& r : by_index) {
    if (r.status == "rejected")
      refused.push_back(&r);
    else if (!std::none_of(r.broke.begin(), r.broke.end(), [](bool b) { return b; }) || r.status == "nonfinite")
      broke.push_back(&r);
  }
  list("violating       ", broke, [](const RowDigest& r) {
    std::string w;
    for (const GuaranteeInfo& g : kGuaranteeTable) {
      if (g.column && r.broke[static_cast<std::size_t>(g.guarantee)]) w += std::string(g.tag) + " ";
    }
    if (r.status == "nonfinite") w += "non-finite ";
    w.pop_back();
    return w;
  });
  list("rejected        ", refused, [](const RowDigest& r) { return r.reason; });
  return o.str();
}

}  // namespace mm::study

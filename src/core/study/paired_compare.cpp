#include "core/study/paired_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/study/sample_draw.hpp"

namespace mm::study {

namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The side's own counts, and its rows by sample (rejected ones left out).
std::map<long, const RowDigest*> by_sample(const std::vector<RowDigest>& rows, PairedSide& side) {
  std::map<long, const RowDigest*> out;
  for (const RowDigest& r : rows) {
    ++side.rows;
    if (r.status == "rejected") {
      ++side.rejected;
      continue;
    }
    for (int g = 0; g < kGuaranteeCount; ++g)
      side.broke[static_cast<std::size_t>(g)] += r.broke[static_cast<std::size_t>(g)];
    out.emplace(r.sample, &r);
  }
  return out;
}

}  // namespace

PairedComparison compare_paired(const std::vector<RowDigest>& a, const std::vector<RowDigest>& b, std::uint64_t seed,
                                int resamples) {
  PairedComparison c;
  const std::map<long, const RowDigest*> ra = by_sample(a, c.a), rb = by_sample(b, c.b);
  for (const auto& [sample, x] : ra) {
    const auto it = rb.find(sample);
    if (it == rb.end()) continue;
    const RowDigest& y = *it->second;
    ++c.pairs;
    c.a.converged += x->converged;
    c.b.converged += y.converged;
    if (x->converged) c.times_a.push_back(x->t_converged);
    if (y.converged) c.times_b.push_back(y.t_converged);
    if (x->converged && y.converged) {
      ++c.both_converged;
      c.differences.push_back(y.t_converged - x->t_converged);
    }
    const bool a_wins = x->converged && (!y.converged || x->t_converged < y.t_converged);
    const bool b_wins = y.converged && (!x->converged || y.t_converged < x->t_converged);
    c.a.faster += a_wins;
    c.b.faster += b_wins;
    c.ties += !a_wins && !b_wins;
  }
  c.median = median_of(c.differences);
  c.low = c.high = c.median;
  c.resamples = c.differences.empty() ? 0 : resamples;
  if (c.resamples > 0) {
    std::mt19937_64 rng = sample_generator(seed, 0, 2);
    const std::size_t n = c.differences.size();
    std::vector<double> medians, draw(n);
    medians.reserve(static_cast<std::size_t>(resamples));
    for (int k = 0; k < resamples; ++k) {
      for (double& d : draw) {
        d = c.differences[std::min(n - 1, static_cast<std::size_t>(unit_uniform(rng) * static_cast<double>(n)))];
      }
      medians.push_back(median_of(draw));
    }
    std::sort(medians.begin(), medians.end());
    const auto at = [&](double p) {
      const double rank = p * static_cast<double>(medians.size() - 1);
      const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
      const std::size_t hi = std::min(lo + 1, medians.size() - 1);
      return medians[lo] + (rank - static_cast<double>(lo)) * (medians[hi] - medians[lo]);
    };
    c.low = at(0.025);
    c.high = at(0.975);
  }
  return c;
}

std::string paired_text(const PairedComparison& c) {
  std::ostringstream o;
  o.precision(4);
  const auto pct = [&](long k) {
    std::ostringstream p;
    p.precision(3);
    p << (c.pairs > 0 ? 100.0 * static_cast<double>(k) / static_cast<double>(c.pairs) : 0.0) << "%";
    return p.str();
  };
  o << "compare          A: " << c.a.label << "\n                 B: " << c.b.label << "\n";
  o << "paired           " << c.pairs << " samples ran on both sides (rejected: A " << c.a.rejected << " of "
    << c.a.rows << ", B " << c.b.rejected << " of " << c.b.rows << ")\n";
  o << "converged        A " << c.a.converged << " (" << pct(c.a.converged) << "), B " << c.b.converged << " ("
    << pct(c.b.converged) << ")\n";
  o << "faster           A " << c.a.faster << " (" << pct(c.a.faster) << "), B " << c.b.faster << " ("
    << pct(c.b.faster) << "), neither " << c.ties << "\n";
  if (c.both_converged > 0) {
    o << "t_converged B-A  median " << c.median << " s, 95% interval [" << c.low << ", " << c.high << "] s (bootstrap, "
      << c.resamples << " resamples of the " << c.both_converged << " samples both converged)\n";
  } else {
    o << "t_converged B-A  no sample converged on both sides\n";
  }
  for (const PairedSide* s : {&c.a, &c.b}) {
    o << (s == &c.a ? "violations A    " : "violations B    ");
    for (const GuaranteeInfo& g : kGuaranteeTable) {
      if (g.column) o << " " << g.breach << ": " << s->broke[static_cast<std::size_t>(g.guarantee)] << ",";
    }
    o.seekp(-1, std::ios_base::end);
    o << "\n";
  }
  return o.str();
}

}  // namespace mm::study

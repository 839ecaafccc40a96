// mmsim-headless sweep-merge OUT.csv SHARD.csv...
//
// Joins the shards of one sweep into the file the unsharded sweep would
// have written (byte for byte but for the wall times), after checking that
// they belong to the same sweep and hold every index exactly once.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "results_file_reader.hpp"
#include "core/util/input_error.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_summary.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::headless {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw InputError("", "sweep-merge: '" + path + "': " + rule);
}

// The rows of the whole sweep: samples=N, or rows=R with --compare.
long samples_of(const ResultsFile& s) {
  const size_t rows = s.identity.find(" rows=");
  if (rows != std::string::npos) return std::strtol(s.identity.c_str() + rows + 6, nullptr, 10);
  const size_t at = s.identity.find(" samples=");
  if (at == std::string::npos) fail(s.path, "its first line has no samples=N");
  return std::strtol(s.identity.c_str() + at + 9, nullptr, 10);
}

}  // namespace

int sweep_merge_command(const std::vector<std::string>& argv) {
  if (argv.size() < 2) {
    throw InputError("", "usage: mmsim-headless sweep-merge OUT.csv SHARD.csv...");
  }
  std::vector<ResultsFile> shards;
  for (size_t i = 1; i < argv.size(); ++i) shards.push_back(read_results_file(argv[i], "sweep-merge"));
  const ResultsFile& ref = shards.front();
  for (const ResultsFile& s : shards) {
    if (s.identity != ref.identity) {
      fail(s.path, "belongs to another sweep than '" + ref.path + "' (first lines differ:\n  " + s.identity + "\n  " +
                       ref.identity + ")");
    }
    if (s.columns != ref.columns) fail(s.path, "its columns differ from those of '" + ref.path + "'");
  }
  const long samples = samples_of(ref);
  std::map<long, std::pair<const std::string*, const std::string*>> rows;  // index -> row, file
  for (const ResultsFile& s : shards) {
    for (const auto& [index, line] : s.rows) {
      if (index >= samples)
        fail(s.path, "row " + std::to_string(index) + " is past samples=" + std::to_string(samples));
      const auto [it, fresh] = rows.emplace(index, std::make_pair(&line, &s.path));
      if (!fresh) {
        fail(s.path, "row " + std::to_string(index) + " is also in '" + *it->second.second +
                         "'; every index must be in exactly one shard");
      }
    }
  }
  if (static_cast<long>(rows.size()) != samples) {
    std::string missing;
    int listed = 0;
    for (long i = 0; i < samples && listed < 10; ++i) {
      if (!rows.count(i)) missing += (listed++ ? ", " : "") + std::to_string(i);
    }
    std::string files;
    for (size_t i = 1; i < argv.size(); ++i) files += (i > 1 ? ", " : "") + argv[i];
    throw InputError("", "sweep-merge: the shards (" + files + ") hold " + std::to_string(rows.size()) + " of the " +
                             std::to_string(samples) + " rows; missing: " + missing +
                             (samples - static_cast<long>(rows.size()) > 10 ? ", ..." : "") +
                             "; every index must be in exactly one shard");
  }

  AtomicFile out(argv[0]);
  out.stream() << ref.identity << "\n" << study::shard_line(0, 1, 0, samples) << "\n" << ref.columns << "\n";
  const std::vector<std::string> names = study::split_csv(ref.columns);
  std::vector<study::RowDigest> digests;
  for (const auto& [index, row] : rows) {
    out.stream() << *row.first << "\n";
    try {
      digests.push_back(study::digest_row(names, study::split_csv(*row.first), study::compare_column(names)));
    } catch (const std::invalid_argument& e) {
      fail(*row.second, "row " + std::to_string(index) + ": " + e.what());
    }
  }
  out.commit();
  std::cerr << study::sweep_summary_text(digests) << "wrote " << argv[0] << " (" << samples << " rows from "
            << shards.size() << " shards)\n";
  return 0;
}

}  // namespace mm::headless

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
#include "core/util/input_error.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_summary.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::headless {

namespace {

struct ShardFile {
  std::string path, identity, columns;
  long first = 0, last = 0;
  std::vector<std::pair<long, std::string>> rows;
};

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw InputError("", "sweep-merge: '" + path + "': " + rule);
}

ShardFile read_shard(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be read");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  ShardFile s;
  s.path = path;
  if (text.empty() || text.back() != '\n') {
    fail(path, "does not end with a complete line (a sweep still running, or cut short?)");
  }
  std::istringstream lines(text);
  std::string shard_line;
  std::getline(lines, s.identity);
  std::getline(lines, shard_line);
  std::getline(lines, s.columns);
  if (s.identity.rfind("# mmsim-headless sweep:", 0) != 0) {
    fail(path, "is not a sweep results file (its first line is not '# mmsim-headless sweep: ...')");
  }
  long shard = 0, count = 0;
  char tail = 0;
  if (std::sscanf(shard_line.c_str(), "# shard: %ld/%ld rows [%ld, %ld%c", &shard, &count, &s.first, &s.last, &tail) !=
          5 ||
      tail != ')') {
    fail(path, "its second line is not '# shard: I/M rows [FIRST, LAST)'");
  }
  const std::vector<std::string> names = study::split_csv(s.columns);
  std::string line;
  while (std::getline(lines, line)) {
    const std::vector<std::string> fields = study::split_csv(line);
    char* end = nullptr;
    const long index = std::strtol(fields[0].c_str(), &end, 10);
    if (fields.size() != names.size() || fields[0].empty() || *end != '\0') {
      fail(path, "row '" + line.substr(0, 40) + "...' does not match the header (" + std::to_string(fields.size()) +
                     " fields, " + std::to_string(names.size()) + " columns)");
    }
    if (index < s.first || index >= s.last) {
      fail(path, "row " + std::to_string(index) + " is outside the shard's rows [" + std::to_string(s.first) + ", " +
                     std::to_string(s.last) + ")");
    }
    s.rows.emplace_back(index, line);
  }
  return s;
}

long samples_of(const ShardFile& s) {
  const size_t at = s.identity.find(" samples=");
  if (at == std::string::npos) fail(s.path, "its first line has no samples=N");
  return std::strtol(s.identity.c_str() + at + 9, nullptr, 10);
}

}  // namespace

int sweep_merge_command(const std::vector<std::string>& argv) {
  if (argv.size() < 2) {
    throw InputError("", "usage: mmsim-headless sweep-merge OUT.csv SHARD.csv...");
  }
  std::vector<ShardFile> shards;
  for (size_t i = 1; i < argv.size(); ++i) shards.push_back(read_shard(argv[i]));
  const ShardFile& ref = shards.front();
  for (const ShardFile& s : shards) {
    if (s.identity != ref.identity) {
      fail(s.path, "belongs to another sweep than '" + ref.path + "' (first lines differ:\n  " + s.identity + "\n  " +
                       ref.identity + ")");
    }
    if (s.columns != ref.columns) fail(s.path, "its columns differ from those of '" + ref.path + "'");
  }
  const long samples = samples_of(ref);
  std::map<long, std::pair<const std::string*, const std::string*>> rows;  // index -> row, file
  for (const ShardFile& s : shards) {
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
      digests.push_back(study::digest_row(names, study::split_csv(*row.first)));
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

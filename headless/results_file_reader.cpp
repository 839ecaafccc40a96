#include "results_file_reader.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/study/sweep_csv.hpp"
#include "core/util/input_error.hpp"

namespace mm::headless {

ResultsFile read_results_file(const std::string& path, const std::string& command) {
  const auto fail = [&](const std::string& where, const std::string& rule) {
    throw InputError("", command + ": '" + where + "': " + rule);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be read");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  ResultsFile s;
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

}  // namespace mm::headless

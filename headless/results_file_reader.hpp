// A sweep's results file read back whole, for sweep-merge and
// sweep-compare: its identity line, its shard's rows, its header and each
// row (by index), checked line by line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mm::headless {

struct ResultsFile {
  std::string path, identity, columns;
  long first = 0, last = 0;                        // the shard's rows [first, last)
  std::vector<std::pair<long, std::string>> rows;  // index, line
};

// Throws InputError "COMMAND: 'PATH': RULE" for a file that cannot be read,
// is cut short or is not a results file, or a row that does not match.
ResultsFile read_results_file(const std::string& path, const std::string& command);

}  // namespace mm::headless

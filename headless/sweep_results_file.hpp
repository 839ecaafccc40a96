// The sweep's results file while it is written: rows go to OUT.partial, one
// write per row (so a crash loses at most the row being written), and the
// file is renamed to OUT only when every row is in. OUT is therefore never
// half-written; OUT.partial is what --resume continues from.
#pragma once

#include <string>
#include <vector>

namespace mm::headless {

class SweepResultsFile {
 public:
  // header: the comment lines and the column header, each ending in '\n'.
  // first: the index of the first row. With resume, the complete rows of an
  // existing OUT.partial with the same header are kept (an incomplete last
  // line is dropped); without it an existing OUT.partial is an error (exit 2).
  SweepResultsFile(std::string path, const std::string& header, long first, bool resume);
  ~SweepResultsFile();
  SweepResultsFile(const SweepResultsFile&) = delete;
  SweepResultsFile& operator=(const SweepResultsFile&) = delete;

  // The rows kept from an earlier run (without '\n'), and the next index.
  const std::vector<std::string>& kept_rows() const { return kept_; }
  long next_index() const { return next_; }

  // Appends one row (without '\n'); IoError if the write fails (a full disk,
  // EFBIG) or OUT.partial is no longer where it was (its directory moved,
  // removed or replaced).
  void append(const std::string& row);
  // Flushes to disk and renames OUT.partial to OUT; IoError on failure.
  void commit();

 private:
  void write_all(const std::string& text);
  void check_in_place();
  std::string path_, partial_;
  int fd_ = -1;
  long next_ = 0;
  size_t columns_ = 0;
  std::vector<std::string> kept_;
};

}  // namespace mm::headless

// A file that appears under its final name only when complete: writes go to
// a temporary name in the same directory, commit() flushes and renames it,
// and destruction without commit() removes the temporary. A reader never
// sees a half-written file, and a failed run leaves nothing behind.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

namespace mm {

class AtomicFile {
 public:
  // Throws IoError if the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks for write errors (e.g. a full disk) and renames; throws
  // IoError on failure, after removing the temporary.
  void commit();

 private:
  std::string path_;
  std::string tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Output could not be written: exit code 2 at the command line, like bad input.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mm

// Files that appear under their final name only when complete: the bytes go
// to "<path>.tmp.<pid>" in the same directory, which is then renamed over
// path. On any failure (disk full, no permission) the temporary is removed,
// nothing is left under path, and IoError names path. A reader never sees a
// half-written file, and a failed run leaves nothing behind. Two front doors
// to the one policy: a stream (AtomicFile) and a whole buffer at once.
#pragma once

#include <cstddef>
#include <cstdint>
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

// The whole of data[0, size) as the file path. Does not allocate: frames a
// few milliseconds apart call it freely.
void write_file_atomically(const char* path, const std::uint8_t* data, std::size_t size);

// Output could not be written: exit code 2 at the command line, like bad input.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mm

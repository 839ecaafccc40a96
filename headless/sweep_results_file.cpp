#include "sweep_results_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/util/input_error.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::headless {

namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// The complete rows that follow `header` in `text`, in index order from
// `first`; `keep` receives them, and the length of text they span is returned.
size_t complete_rows(const std::string& text, size_t header_size, size_t columns, long first,
                     std::vector<std::string>& keep) {
  size_t pos = header_size;
  long want = first;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // the last line was being written
    const std::string line = text.substr(pos, nl - pos);
    const std::vector<std::string> fields = study::split_csv(line);
    if (fields.size() != columns || fields[0] != std::to_string(want)) break;
    keep.push_back(line);
    ++want;
    pos = nl + 1;
  }
  return pos;
}

}  // namespace

SweepResultsFile::SweepResultsFile(std::string path, const std::string& header, long first, bool resume)
    : path_(std::move(path)), partial_(path_ + ".partial"), next_(first) {
  struct stat st {};
  if (path_.empty()) throw IoError("--out: empty file name");
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw IoError("cannot write '" + path_ + "': it exists and is not a regular file");
  }
  const std::string columns_line = header.substr(header.rfind('\n', header.size() - 2) + 1);
  columns_ = study::split_csv(columns_line.substr(0, columns_line.size() - 1)).size();

  const bool exists = ::stat(partial_.c_str(), &st) == 0;
  if (exists && !resume) {
    throw IoError("'" + partial_ +
                  "' exists from an interrupted sweep: continue it with "
                  "--resume (same arguments), or remove it");
  }
  std::string text;
  if (exists) {
    std::ifstream in(partial_, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    if (!in) throw IoError("cannot read '" + partial_ + "' to resume: " + std::strerror(errno));
    text = all.str();
  }
  size_t keep_bytes = 0;
  if (text.size() >= header.size() && text.compare(0, header.size(), header) == 0) {
    keep_bytes = complete_rows(text, header.size(), columns_, first, kept_);
    next_ = first + static_cast<long>(kept_.size());
  } else if (!text.empty() && header.compare(0, text.size(), text) != 0) {
    // Not a header cut short: another sweep's file.
    throw InputError("--resume", "cannot resume from '" + partial_ +
                                     "': it was written by a different sweep or shard (its "
                                     "header differs; first line '" +
                                     first_line(text) + "', expected '" + first_line(header) +
                                     "'); run with the same arguments, or remove it");
  }
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError("cannot write '" + partial_ + "': " + std::strerror(errno));
  // Drop what follows the last complete row, then append after it.
  if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    throw IoError("cannot write '" + partial_ + "': " + std::strerror(errno));
  }
  if (keep_bytes == 0) write_all(header);
}

SweepResultsFile::~SweepResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepResultsFile::write_all(const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      throw IoError("writing '" + partial_ + "' failed before row " + std::to_string(next_) + ": " + why +
                    "; the rows before it are kept there, continue with --resume");
    }
    done += static_cast<size_t>(n);
  }
}

void SweepResultsFile::check_in_place() {
  struct stat mine {
  }, there{};
  if (::fstat(fd_, &mine) != 0 || ::stat(partial_.c_str(), &there) != 0 || mine.st_dev != there.st_dev ||
      mine.st_ino != there.st_ino) {
    throw IoError("'" + partial_ +
                  "' is no longer there (its directory was moved, removed or "
                  "replaced) after row " +
                  std::to_string(next_ - 1) + "; stopping");
  }
}

void SweepResultsFile::append(const std::string& row) {
  write_all(row + "\n");
  ++next_;
  check_in_place();
}

void SweepResultsFile::commit() {
  check_in_place();
  if (::fsync(fd_) != 0) {
    throw IoError("writing '" + partial_ + "' failed: " + std::strerror(errno) + "; continue with --resume");
  }
  ::close(fd_);
  fd_ = -1;
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    throw IoError("cannot create '" + path_ + "' from '" + partial_ + "': " + std::strerror(errno));
  }
}

}  // namespace mm::headless

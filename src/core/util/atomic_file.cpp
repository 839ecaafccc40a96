#include "core/util/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace mm {

namespace {

[[noreturn]] void fail(const char* what, const char* path, int error) {
  throw IoError(std::string(what) + " '" + path + "': " + std::strerror(error));
}

// "<path>.tmp.<pid>" into tmp, without allocating.
void temporary_name(char (&tmp)[PATH_MAX], const char* path) {
  if (std::snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, static_cast<long>(::getpid())) >=
      static_cast<int>(sizeof tmp)) {
    fail("cannot write", path, ENAMETOOLONG);
  }
}

// The last step of both front doors: the complete temporary becomes path.
void rename_into_place(const char* tmp, const char* path) {
  if (std::rename(tmp, path) != 0) {
    const int error = errno;
    std::remove(tmp);
    fail("cannot create", path, error);
  }
}

}  // namespace

void write_file_atomically(const char* path, const std::uint8_t* data, std::size_t size) {
  char tmp[PATH_MAX];
  temporary_name(tmp, path);
  const int fd = ::open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write", path, errno);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(tmp);
      fail("cannot write", path, error);
    }
    done += static_cast<std::size_t>(n);
  }
  // close() can be where a full disk (or NFS) reports the failure.
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp);
    fail("cannot write", path, error);
  }
  rename_into_place(tmp, path);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // Renaming over a directory fails late, and over a device or a pipe
  // would replace it: refuse both before anything is written.
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  if (path_.empty()) throw IoError("cannot write '': empty file name");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw IoError("cannot write '" + path_ + "': it exists and is not a regular file");
  }
  char tmp[PATH_MAX];
  temporary_name(tmp, path_.c_str());
  tmp_path_ = tmp;
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool write_ok = static_cast<bool>(out_);
  out_.close();
  if (!write_ok || out_.fail()) {
    std::remove(tmp_path_.c_str());
    committed_ = true;
    throw IoError("writing '" + path_ + "' failed (disk full or not writable); nothing was written");
  }
  committed_ = true;  // from here on, rename_into_place removes the temporary itself
  rename_into_place(tmp_path_.c_str(), path_.c_str());
}

}  // namespace mm

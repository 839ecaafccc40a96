#include "headless/render/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/util/atomic_file.hpp"

namespace mm::headless {

namespace {

[[noreturn]] void fail(const char* what, const char* path, int error) {
  throw IoError(std::string(what) + " '" + path + "': " + std::strerror(error));
}

}  // namespace

void write_file_atomically(const char* path, const std::uint8_t* data, std::size_t size) {
  char tmp[PATH_MAX];
  if (std::snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, static_cast<long>(::getpid())) >=
      static_cast<int>(sizeof tmp)) {
    fail("cannot write", path, ENAMETOOLONG);
  }
  const int fd = ::open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write", path, errno);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(tmp);
      fail("cannot write", path, error);
    }
    done += static_cast<size_t>(n);
  }
  // close() can be where a full disk (or NFS) reports the failure.
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp);
    fail("cannot write", path, error);
  }
  if (::rename(tmp, path) != 0) {
    const int error = errno;
    ::unlink(tmp);
    fail("cannot create", path, error);
  }
}

}  // namespace mm::headless

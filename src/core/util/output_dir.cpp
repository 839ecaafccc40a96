#include "core/util/output_dir.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/util/atomic_file.hpp"

namespace mm {

OutputDir::OutputDir(std::string path) : path_(std::move(path)) {
  while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
  if (::mkdir(path_.c_str(), 0755) == 0) {
    created_ = true;
    return;
  }
  const int error = errno;
  struct stat st {};
  if (error == EEXIST && ::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return;
    throw IoError("cannot write frames in '" + path_ + "': it is not a directory");
  }
  throw IoError("cannot create directory '" + path_ + "': " + std::strerror(error));
}

OutputDir::~OutputDir() {
  if (created_ && !keep_) ::rmdir(path_.c_str());  // fails, harmlessly, unless empty
}

}  // namespace mm

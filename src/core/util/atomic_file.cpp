#include "core/util/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace mm {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // Renaming over a directory fails late, and over a device or a pipe
  // would replace it: refuse both before anything is written.
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  if (path_.empty()) throw IoError("cannot write '': empty file name");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw IoError("cannot write '" + path_ + "': it exists and is not a regular file");
  }
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid());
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
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    committed_ = true;
    throw IoError("cannot create '" + path_ + "': " + why);
  }
  committed_ = true;
}

}  // namespace mm

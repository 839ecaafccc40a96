// The --frames directory: created if missing (its parent must exist), and
// removed again if this run created it and a failure left it empty.
#pragma once

#include <string>

namespace mm {

class OutputDir {
 public:
  // Throws IoError naming the path if it cannot be created or is not a
  // directory.
  explicit OutputDir(std::string path);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  void keep() { keep_ = true; }

 private:
  std::string path_;
  bool created_ = false;
  bool keep_ = false;
};

}  // namespace mm

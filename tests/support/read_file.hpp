// A whole file's bytes, for the tests that compare outputs ("" if it cannot
// be read: the comparison then fails and names the file).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mm::test {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mm::test

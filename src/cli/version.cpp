#include "cli/version.hpp"

namespace mm::cli {

// Generated at every build (src/cli/CMakeLists.txt).
extern const char kVersion[];
extern const char kGitCommit[];

std::string version_line(const std::string& program) {
  return program + " " + kVersion + " (commit " + kGitCommit + ")\n";
}

}  // namespace mm::cli

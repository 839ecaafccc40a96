// The version of mmsim (project(mmsim VERSION ...) in CMakeLists.txt) and the
// git commit it was built from, as both programs' --version prints them.
#pragma once

#include <string>

namespace mm::cli {

// "PROGRAM VERSION (commit HASH)\n"; HASH is "unknown" when the build was
// not made from a git checkout (cmake/git_commit_script.cmake).
std::string version_line(const std::string& program);

}  // namespace mm::cli

#include "app/session_file.hpp"

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "app/xdg_dir.hpp"
#include "core/util/atomic_file.hpp"

namespace mm::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "session-";
constexpr const char* kSuffix = ".toml";

// The process a session file belongs to, from its name; -1 for other files.
long session_pid(const fs::path& file) {
  const std::string name = file.filename().string();
  const std::string prefix = kPrefix, suffix = kSuffix;
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return -1;
  }
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
  return std::stol(digits);
}

bool running(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

std::string state_dir() { return xdg_mmsim_dir("XDG_STATE_HOME", ".local/state"); }

SessionFile::SessionFile(std::string dir, long pid) {
  if (!dir.empty()) path_ = (fs::path(dir) / (kPrefix + std::to_string(pid) + kSuffix)).string();
}

bool SessionFile::save(const std::string& text) {
  if (path_.empty()) return false;
  try {
    AtomicFile file(path_);
    file.stream() << text;
    file.commit();
    return true;
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();
    return false;
  }
}

void SessionFile::remove() {
  if (path_.empty()) return;
  std::error_code ec;
  fs::remove(path_, ec);
}

std::optional<std::string> orphaned_session(const std::string& dir, const std::string& own) {
  if (dir.empty()) return std::nullopt;
  std::optional<std::string> newest;
  fs::file_time_type newest_time{};
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const long pid = session_pid(e.path());
    if (pid <= 0 || e.path().string() == own || running(pid)) continue;
    const fs::file_time_type t = e.last_write_time(ec);
    if (ec) continue;
    if (!newest || t > newest_time) {
      newest = e.path().string();
      newest_time = t;
    }
  }
  return newest;
}

}  // namespace mm::app

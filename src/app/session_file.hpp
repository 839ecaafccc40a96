// The parameters in force, kept safe while the window runs: after every
// applied edit, undo, open and target drop, the window writes what
// --dump-params-on-exit would write (scenario_file.hpp) to its own file in
// the state folder, $XDG_STATE_HOME/mmsim/ (~/.local/state/mmsim/), named
// after its process, atomically. A clean exit removes the file. A file
// whose process is gone is what an unclean exit (a kill, a crash) left:
// the next window says so and offers to restore the newest one (the
// panel's Restore, or --restore).
#pragma once

#include <optional>
#include <string>

namespace mm::app {

// The state folder, created if missing; "" when there is no HOME either.
std::string state_dir();

class SessionFile {
 public:
  // dir: the state folder ("" : keep nothing); pid: this window's process.
  SessionFile(std::string dir, long pid);
  // Writes text atomically; returns false (and keeps the old file) when it
  // cannot, once noting why in `error`.
  bool save(const std::string& text);
  // The clean exit: the file goes.
  void remove();
  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }

 private:
  std::string path_;
  std::string error_;
};

// The newest session file in dir whose process is no longer running (an
// unclean exit's), other than `own`; nullopt when there is none.
std::optional<std::string> orphaned_session(const std::string& dir, const std::string& own);

}  // namespace mm::app

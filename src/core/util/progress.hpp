// Progress of a long job on stderr: on a terminal a bar redrawn in place
// (at most 10 times a second) with the rate and the ETA; otherwise (a pipe,
// a log file) one plain line every `line_every_s` seconds, so logs stay short.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace mm {

// "LABEL [#########...........]  412/1000  41%  35.2/s  ETA 0:17"; bar_width 0: no bar.
std::string progress_text(const std::string& label, long done, long total, double elapsed_s, int bar_width);

// "0:17", "12:05", "1:02:03"; "?" when not finite.
std::string clock_text(double seconds);

class Progress {
 public:
  // tty: draw the bar (the caller decides, e.g. isatty(fileno(out))).
  Progress(std::string label, long total, std::FILE* out, bool tty, double line_every_s = 10.0);
  // For a terminal on stderr, and plain lines otherwise.
  static Progress for_stderr(std::string label, long total);
  // Ends a bar left unfinished (an error) with a newline, so the message
  // that follows starts on its own line.
  ~Progress();
  Progress(Progress&&) = default;

  // done items so far; elapsed_s since the start (the steady clock by default).
  void update(long done);
  void update(long done, double elapsed_s);
  // The last state: on a terminal the full bar and a newline, elsewhere a
  // closing line if any periodic line was printed.
  void finish(long done);
  void finish(long done, double elapsed_s);

 private:
  double elapsed() const;
  std::string label_;
  long total_;
  std::FILE* out_;
  bool tty_;
  double every_s_;
  double last_s_ = -1e300;
  bool printed_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace mm

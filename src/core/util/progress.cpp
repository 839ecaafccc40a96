#include "core/util/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace mm {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

std::string progress_text(const std::string& label, long done, long total, double elapsed_s, int bar_width) {
  const double frac = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1.0;
  std::string text = label;
  if (bar_width > 0) {
    const int full = static_cast<int>(frac * bar_width);
    text += " [" + std::string(static_cast<size_t>(full), '#') +
            std::string(static_cast<size_t>(bar_width - full), '.') + "]";
  }
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : NAN;
  char buf[128];
  std::snprintf(buf, sizeof buf, "  %ld/%ld  %3d%%  %.1f/s  ETA %s", done, total,
                static_cast<int>(std::floor(100 * frac)), rate, clock_text(eta).c_str());
  return text + buf;
}

Progress::Progress(std::string label, long total, std::FILE* out, bool tty, double line_every_s)
    : label_(std::move(label)), total_(total), out_(out), tty_(tty), every_s_(line_every_s) {}

Progress Progress::for_stderr(std::string label, long total) {
  return Progress(std::move(label), total, stderr, ::isatty(STDERR_FILENO) == 1);
}

Progress::~Progress() {
  if (tty_ && printed_ && !finished_) std::fputc('\n', out_);
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long done) { update(done, elapsed()); }
void Progress::finish(long done) { finish(done, elapsed()); }

void Progress::update(long done, double elapsed_s) {
  if (tty_) {
    if (elapsed_s - last_s_ < 0.1) return;
    // \r and "erase to end of line": the bar is redrawn in place.
    std::fprintf(out_, "\r%s\x1b[K", progress_text(label_, done, total_, elapsed_s, 30).c_str());
  } else {
    if (elapsed_s < every_s_ || elapsed_s - last_s_ < every_s_) return;
    std::fprintf(out_, "%s\n", progress_text(label_, done, total_, elapsed_s, 0).c_str());
  }
  std::fflush(out_);
  last_s_ = elapsed_s;
  printed_ = true;
}

void Progress::finish(long done, double elapsed_s) {
  finished_ = true;
  if (tty_) {
    std::fprintf(out_, "\r%s\x1b[K\n", progress_text(label_, done, total_, elapsed_s, 30).c_str());
  } else if (printed_) {
    std::fprintf(out_, "%s\n", progress_text(label_, done, total_, elapsed_s, 0).c_str());
  }
  std::fflush(out_);
}

}  // namespace mm

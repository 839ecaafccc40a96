#include "offscreen/video_pipe.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/util/atomic_file.hpp"

extern char** environ;

namespace mm::offscreen {

namespace {

// "out/clip.mp4" -> "out/clip.tmp.mp4": the same extension, so ffmpeg picks
// the same container for the temporary as for the final name.
std::string temporary_name(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string ext = p.has_extension() ? p.extension().string() : ".mp4";
  std::filesystem::path tmp = p;
  tmp.replace_filename(p.stem().string() + ".tmp" + ext);
  return tmp.string();
}

// Runs argv with stdout to a pipe and returns what it printed ("" when it
// cannot be started).
std::string output_of(std::vector<std::string> args) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return "";
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string out;
  if (spawned == 0) {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    int raw = 0;
    while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
    }
  }
  ::close(fds[0]);
  return out;
}

// The output options of a format, before the file name.
std::vector<std::string> encoder_args(const VideoFormat& f) {
  if (std::string(f.extension) == ".gif") {
    // One palette for the whole clip from the pixels that change, then
    // applied with an ordered dither: the scene's flat colours stay flat.
    return {"-vf",
            "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=5:diff_mode="
            "rectangle",
            "-loop", "0"};
  }
  if (std::string(f.extension) == ".webm") {
    // Constant quality, and the fast real-time settings: a clip of the
    // scene's flat shapes needs no slow search.
    return {"-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p",   "-crf", "32",      "-b:v",
            "0",    "-deadline",  "realtime", "-cpu-used", "8",    "-row-mt", "1"};
  }
  return {"-c:v", "libx264", "-pix_fmt", "yuv420p"};
}

std::string format_fps(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", fps);
  return text;
}

}  // namespace

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/ffmpeg";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return "";
}

const VideoFormat* video_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const VideoFormat& f : kVideoFormats) {
    if (ext == f.extension) return &f;
  }
  return nullptr;
}

std::string video_extensions(const std::vector<const VideoFormat*>& formats) {
  std::string out;
  for (std::size_t i = 0; i < formats.size(); ++i) {
    if (i > 0) out += i + 1 == formats.size() ? " or " : ", ";
    out += formats[i]->extension;
  }
  return out;
}

std::vector<const VideoFormat*> writable_formats(const std::string& ffmpeg) {
  const std::string listed = output_of({ffmpeg, "-hide_banner", "-encoders"});
  std::vector<const VideoFormat*> out;
  for (const VideoFormat& f : kVideoFormats) {
    // A line of the list: " V....D libx264   libx264 H.264 ...": the name
    // between spaces after the flags.
    if (listed.find(" " + std::string(f.encoder) + " ") != std::string::npos) out.push_back(&f);
  }
  return out;
}

std::string video_format_refusal(const std::string& path) {
  if (video_format(path)) return "";
  std::vector<const VideoFormat*> all;
  for (const VideoFormat& f : kVideoFormats) all.push_back(&f);
  return "the video's format follows its extension: " + video_extensions(all) + "; name the file so, e.g. run.gif";
}

std::string video_encoder_refusal(const std::string& ffmpeg, const std::string& path) {
  if (ffmpeg.empty()) return "ffmpeg is not on PATH; install it (Debian package ffmpeg)";
  const VideoFormat* format = video_format(path);
  if (format == nullptr) return video_format_refusal(path);
  const std::vector<const VideoFormat*> writable = writable_formats(ffmpeg);
  for (const VideoFormat* f : writable) {
    if (f == format) return "";
  }
  return ffmpeg + " has no '" + format->encoder + "' encoder, so it cannot write " + format->extension +
         (writable.empty() ? "; it writes none of the formats a video takes"
                           : "; formats that work here: " + video_extensions(writable));
}

VideoPipe::VideoPipe(const std::string& ffmpeg, std::string path, int width, int height, double fps)
    : path_(std::move(path)), tmp_path_(temporary_name(path_)), width_(width), height_(height) {
  // Create the temporary ourselves first: an unwritable place fails here,
  // with a clear message, before any frame is rendered.
  const int probe = ::open(tmp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (probe < 0) {
    throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  ::close(probe);

  // A dead ffmpeg must give EPIPE on write, not kill this process.
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::unlink(tmp_path_.c_str());
    throw IoError("cannot start ffmpeg for '" + path_ + "': " + std::strerror(errno));
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {ffmpeg, "-hide_banner",  "-loglevel", "error", "-nostats", "-y",
                                   "-f",   "rawvideo",      "-pix_fmt",  "rgba",  "-s",       size,
                                   "-r",   format_fps(fps), "-i",        "-"};
  const VideoFormat* format = video_format(path_);
  for (const std::string& a : encoder_args(format ? *format : kVideoFormats[0])) args.push_back(a);
  args.push_back(tmp_path_);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const int spawned = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    ::unlink(tmp_path_.c_str());
    pid_ = -1;
    throw IoError("cannot start '" + ffmpeg + "' for '" + path_ + "': " + std::strerror(spawned));
  }
  fd_ = fds[1];
}

VideoPipe::~VideoPipe() {
  if (committed_) return;
  int status = 0;
  close_and_wait(status);
  ::unlink(tmp_path_.c_str());
}

void VideoPipe::write_frame(const std::uint8_t* rgba) {
  // Top row first, as rawvideo expects.
  const size_t stride = static_cast<size_t>(width_) * 4;
  for (int y = height_ - 1; y >= 0; --y) {
    const std::uint8_t* row = rgba + static_cast<size_t>(y) * stride;
    size_t done = 0;
    while (done < stride) {
      const ssize_t n = ::write(fd_, row + done, stride - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        throw IoError("cannot write '" + path_ + "': ffmpeg stopped reading frames (" +
                      std::strerror(n < 0 ? errno : EPIPE) + ")");
      }
      done += static_cast<size_t>(n);
    }
  }
}

void VideoPipe::close_and_wait(int& status) {
  if (fd_ >= 0) {
    ::close(fd_);  // end of input: ffmpeg finishes the file and exits
    fd_ = -1;
  }
  status = -1;
  if (pid_ > 0) {
    int raw = 0;
    while (::waitpid(pid_, &raw, 0) < 0 && errno == EINTR) {
    }
    status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    pid_ = -1;
  }
}

void VideoPipe::commit() {
  int status = 0;
  close_and_wait(status);
  committed_ = true;
  if (status != 0) {
    ::unlink(tmp_path_.c_str());
    throw IoError("cannot write '" + path_ + "': ffmpeg failed (exit status " + std::to_string(status) + ")");
  }
  if (::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp_path_.c_str());
    throw IoError("cannot create '" + path_ + "': " + std::strerror(error));
  }
}

}  // namespace mm::offscreen

// --video: raw RGBA frames piped to an ffmpeg child process, which encodes
// them (H.264 in yuv420p for an .mp4) into a temporary file that is renamed
// when ffmpeg has finished successfully.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace mm::offscreen {

// The ffmpeg executable on PATH, or "" when there is none.
std::string find_ffmpeg();

class VideoPipe {
 public:
  // Starts ffmpeg writing FILE.tmp.EXT next to path. Throws IoError when the
  // temporary cannot be created or ffmpeg cannot be started.
  VideoPipe(const std::string& ffmpeg, std::string path, int width, int height, double fps);
  // Without commit(): stops ffmpeg and removes the temporary.
  ~VideoPipe();
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  // One frame: width * height * 4 bytes, rows bottom to top (GL order).
  void write_frame(const std::uint8_t* rgba_bottom_up);
  // Ends the stream, waits for ffmpeg and renames the file; IoError if
  // ffmpeg failed.
  void commit();

  const std::string& path() const { return path_; }

 private:
  void close_and_wait(int& status);

  std::string path_, tmp_path_;
  int width_, height_;
  int fd_ = -1;  // ffmpeg's stdin
  pid_t pid_ = -1;
  bool committed_ = false;
};

}  // namespace mm::offscreen

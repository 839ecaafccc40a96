// --video: raw RGBA frames piped to an ffmpeg child process, which encodes
// them into a temporary file that is renamed when ffmpeg has finished
// successfully. The container follows the file's extension: .mp4 (H.264),
// .webm (VP9), both in yuv420p, or .gif (a palette made from the whole
// clip, then applied: a few colours, so the file stays small).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mm::offscreen {

// The ffmpeg executable on PATH, or "" when there is none.
std::string find_ffmpeg();

struct VideoFormat {
  const char* extension;  // ".mp4", lower case
  const char* encoder;    // ffmpeg's name for it ("libx264"), as -encoders lists it
  bool even_size;         // yuv420p: width and height must be even
};
inline constexpr VideoFormat kVideoFormats[] = {
    {".mp4", "libx264", true},
    {".webm", "libvpx-vp9", true},
    {".gif", "gif", false},
};
// The format of path by its extension (any case); nullptr for another.
const VideoFormat* video_format(const std::string& path);
// ".mp4, .webm or .gif": the extensions of formats, for messages.
std::string video_extensions(const std::vector<const VideoFormat*>& formats);
// The formats this ffmpeg can write (it lists their encoders).
std::vector<const VideoFormat*> writable_formats(const std::string& ffmpeg);

// Why a video cannot be written to path, as the end of a message ("the
// video's format follows its extension: ..."), or "" when it can: by the
// extension alone, then (video_encoder_refusal) with ffmpeg, the result of
// find_ffmpeg (a missing one, or one that does not list the encoder).
std::string video_format_refusal(const std::string& path);
std::string video_encoder_refusal(const std::string& ffmpeg, const std::string& path);

class VideoPipe {
 public:
  // Starts ffmpeg writing FILE.tmp.EXT next to path, in path's format
  // (video_format must know it). Throws IoError when the temporary cannot be
  // created or ffmpeg cannot be started.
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

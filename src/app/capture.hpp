// Pictures of the window: F12 screenshots, --screenshot-on-exit and the
// panel's PNG recording. All read the drawn frame back (scene and panel)
// before it is swapped to the screen.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mm::app {

class AppState;

// The first free mmsim-screenshot-<n>.png (n = 1, 2, ...) in the working dir.
std::string next_screenshot_name();

// Reads the current framebuffer (width x height drawable pixels) and writes
// it as a PNG. Throws IoError or std::runtime_error.
void save_framebuffer(const std::string& path, int width, int height,
                      std::vector<std::uint8_t>& scratch);

// A PNG sequence, frame_000000.png, frame_000001.png, ... in one directory,
// as mmsim-headless render names them; one file per drawn frame.
class FrameRecorder {
 public:
  // Creates dir if needed; throws IoError.
  void start(const std::string& dir);
  void stop() { active_ = false; }
  bool active() const { return active_; }
  long frames() const { return next_; }
  // Writes the current framebuffer as the next frame.
  void capture(int width, int height);

 private:
  bool active_ = false;
  std::string dir_;
  long next_ = 0;
  std::vector<std::uint8_t> pixels_;
};

// After a frame is drawn: the next recorded frame, if recording, and the
// F12 screenshot, if asked for. Failures go to the panel's status line;
// they never stop the run.
void take_pictures(AppState& app, FrameRecorder& recorder, int width, int height,
                   std::vector<std::uint8_t>& scratch);

}  // namespace mm::app

// Pictures of the window: F12 screenshots, --screenshot-on-exit and the
// panel's PNG recording. All read the drawn frame back (scene and panel)
// before it is swapped to the screen.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/run.hpp"
#include "render/frames_manifest.hpp"
#include "scene/camera.hpp"

namespace mm::app {

class AppState;

// The first free mmsim-screenshot-<n>.png (n = 1, 2, ...) in the working dir.
std::string next_screenshot_name();

// Reads the current framebuffer (width x height drawable pixels) and writes
// it as a PNG. Throws IoError or std::runtime_error.
void save_framebuffer(const std::string& path, int width, int height, std::vector<std::uint8_t>& scratch);

// A PNG sequence, frame_000000.png, frame_000001.png, ... in one directory,
// as mmsim-headless render names them; one file per drawn frame.
// Records a PNG sequence in the format of mmsim-headless render: one frame
// per 1/fps of simulated time from the start of the recording
// (frame_000000.png, ...), and DIR/frames.json when it stops. A frame is
// the first picture drawn at or after its time, so it may show a state up
// to one drawn frame later (frames.json gives the step it shows).
class FrameRecorder {
 public:
  // Creates dir if needed; throws IoError.
  void start(const std::string& dir, const Run& run, const scene::Camera& camera, double fps = 30.0);
  // Writes frames.json (atomically); throws IoError.
  void stop();
  bool active() const { return active_; }
  long frames() const { return static_cast<long>(manifest_.frames.size()); }
  // Writes the current framebuffer if a frame is due at the run's time.
  void capture(int width, int height, const Run& run);

 private:
  bool active_ = false;
  std::string dir_;
  double t0_ = 0.0;  // sim time when recording started [s]
  render::FramesManifest manifest_;
  std::vector<std::uint8_t> pixels_;
};

// After a frame is drawn: the next recorded frame, if recording, and the
// F12 screenshot, if asked for. Failures go to the panel's status line;
// they never stop the run.
void take_pictures(AppState& app, FrameRecorder& recorder, int width, int height, std::vector<std::uint8_t>& scratch);

}  // namespace mm::app

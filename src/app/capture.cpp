#include "app/capture.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <system_error>

#include "app/app_state.hpp"
#include "app/png_file.hpp"
#include "core/util/atomic_file.hpp"
#include "render/gl.hpp"

namespace mm::app {

namespace {

void read_framebuffer(int width, int height, std::vector<std::uint8_t>& rgba) {
  rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

}  // namespace

std::string next_screenshot_name() {
  std::error_code ec;
  for (int n = 1;; ++n) {
    std::string name = "mmsim-screenshot-" + std::to_string(n) + ".png";
    if (!std::filesystem::exists(name, ec)) return name;
  }
}

void save_framebuffer(const std::string& path, int width, int height,
                      std::vector<std::uint8_t>& scratch) {
  read_framebuffer(width, height, scratch);
  write_png(path, scratch, width, height);
}

void FrameRecorder::start(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    throw IoError("cannot create the recording directory '" + dir + "'");
  }
  dir_ = dir;
  next_ = 0;
  active_ = true;
}

void FrameRecorder::capture(int width, int height) {
  if (!active_) return;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", next_);
  save_framebuffer((std::filesystem::path(dir_) / name).string(), width, height, pixels_);
  ++next_;
}

void take_pictures(AppState& app, FrameRecorder& recorder, int width, int height,
                   std::vector<std::uint8_t>& scratch) {
  ui::PanelModel& m = app.panel;
  if (recorder.active()) {
    try {
      recorder.capture(width, height);
      m.recorded_frames = static_cast<int>(recorder.frames());
    } catch (const std::exception& e) {
      recorder.stop();
      m.recording = false;
      m.status = std::string("recording stopped: ") + e.what();
    }
  }
  if (app.screenshot_requested) {
    app.screenshot_requested = false;
    const std::string name = next_screenshot_name();
    try {
      save_framebuffer(name, width, height, scratch);
      m.status = "saved " + name;
    } catch (const std::exception& e) {
      m.status = std::string("screenshot failed: ") + e.what();
    }
  }
}

}  // namespace mm::app

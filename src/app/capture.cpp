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

void save_framebuffer(const std::string& path, int width, int height, std::vector<std::uint8_t>& scratch) {
  read_framebuffer(width, height, scratch);
  write_png(path, scratch, width, height);
}

void FrameRecorder::start(const std::string& dir, const Run& sim, const scene::Camera& camera, double fps) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    throw IoError("cannot create the recording directory '" + dir + "'");
  }
  dir_ = dir;
  t0_ = sim.time();
  manifest_ = render::FramesManifest{};
  manifest_.fps = fps;
  manifest_.dt = sim.spec().sim.dt;
  manifest_.scenario_name = sim.spec().name;
  manifest_.scenario_source = sim.spec().source;
  manifest_.camera = camera;
  active_ = true;
}

void FrameRecorder::stop() {
  if (!active_) return;
  active_ = false;
  AtomicFile file((std::filesystem::path(dir_) / "frames.json").string());
  file.stream() << render::manifest_json(manifest_);
  file.commit();
}

void FrameRecorder::capture(int width, int height, const Run& sim) {
  if (!active_) return;
  // Every frame due by now gets this picture: when drawing is slower than
  // the frame rate (or the sim runs fast), a frame repeats rather than
  // going missing.
  bool have_pixels = false;
  for (long index = frames(); sim.time() - t0_ + 1e-9 >= index / manifest_.fps; ++index) {
    if (!have_pixels) read_framebuffer(width, height, pixels_);
    have_pixels = true;
    write_png((std::filesystem::path(dir_) / render::frame_file_name(index)).string(), pixels_, width, height);
    manifest_.width = width;
    manifest_.height = height;
    manifest_.frames.push_back({index, index / manifest_.fps, sim.step_count(), sim.headline_mode()});
  }
}

void take_pictures(AppState& app, FrameRecorder& recorder, int width, int height, std::vector<std::uint8_t>& scratch) {
  ui::PanelModel& m = app.panel;
  if (recorder.active()) {
    try {
      recorder.capture(width, height, app.run());
      m.recorded_frames = static_cast<int>(recorder.frames());
    } catch (const std::exception& e) {
      try {
        recorder.stop();
      } catch (const std::exception&) {
      }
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

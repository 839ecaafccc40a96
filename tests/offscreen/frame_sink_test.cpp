// The frame sink on real frames: rendered frames of the paper scenario,
// encoded by several encoder threads, each decode (libpng) to exactly the
// RGB that was handed to the sink, under its own index; and every PNG
// encoder setting decodes to the same pixels as the frames' encoder.
#include "offscreen/frame_sink.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "offscreen/osmesa_context.hpp"
#include "render/gl_renderer.hpp"
#include "render/png_encoder.hpp"
#include "core/util/atomic_file.hpp"
#include "render/png_read.hpp"
#include "scene/camera_fit.hpp"
#include "scene/history.hpp"
#include "scene/scene_builder.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kW = 1280, kH = 720;

// Frames of the paper scenario every `every` seconds of sim time, as read
// back (RGBA, bottom row first).
std::vector<std::vector<std::uint8_t>> rendered_frames(int count, double every) {
  const mm::Scenario scenario = mm::load_scenario_arg("");
  mm::Simulation sim(scenario);
  mm::offscreen::OsMesaContext gl(kW, kH);
  mm::render::Renderer renderer;
  renderer.init();
  mm::scene::History history(scenario.sim.dt);
  const mm::scene::Camera camera = mm::scene::fit_camera(sim, kW, kH);
  mm::scene::Scene scene;
  std::vector<std::vector<std::uint8_t>> frames;
  history.record(sim);
  for (int k = 0; k < count; ++k) {
    while (sim.time() < k * every) {
      sim.step();
      history.record(sim);
    }
    mm::scene::build_scene(sim, history, nullptr, camera, mm::scene::SceneOptions{}, scene);
    renderer.draw(scene, camera);
    frames.emplace_back();
    renderer.read_pixels(frames.back());
  }
  return frames;
}

// The number of pixels whose decoded RGB differs from the RGBA buffer (PNG
// row y is GL row kH-1-y), or -1 when the file does not decode at the size.
long differing_pixels(const mm::test::Image& img, const std::vector<std::uint8_t>& rgba) {
  if (!img.error.empty() || img.width != kW || img.height != kH) return -1;
  long differ = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* want = &rgba[(static_cast<size_t>(kH - 1 - y) * kW + static_cast<size_t>(x)) * 4];
      const std::uint8_t* got = img.at(x, y);
      if (got[0] != want[0] || got[1] != want[1] || got[2] != want[2] || got[3] != 255) ++differ;
    }
  }
  return differ;
}

class FrameSinkTest : public ::testing::Test {
 protected:
  FrameSinkTest() {
    dir_ = fs::temp_directory_path() / ("frame_sink_test." + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  ~FrameSinkTest() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FrameSinkTest, FramesWrittenBySeveralEncodersDecodeToTheirOwnPixels) {
  // 2 s apart: the robot moves between frames, so a frame under another
  // index would not match.
  const auto frames = rendered_frames(10, 2.0);
  ASSERT_NE(frames[0], frames[1]);
  {
    mm::offscreen::FrameSink sink(dir_.string(), kW, kH, nullptr, 5, 3);
    ASSERT_EQ(sink.encoders(), 3);
    for (const auto& f : frames) {
      sink.acquire() = f;
      sink.submit();
    }
    sink.finish();
    EXPECT_EQ(sink.frames_written(), 15);
  }
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string name = mm::offscreen::FrameSink::frame_name(static_cast<long>(k) + 5);
    EXPECT_EQ(differing_pixels(mm::test::read_png((dir_ / name).string()), frames[k]), 0) << name;
  }
  // Nothing else: no temporary, no frame before the first index.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 10);
}

TEST_F(FrameSinkTest, EverySettingDecodesToTheSamePixels) {
  const auto frames = rendered_frames(3, 4.0);
  using mm::render::DeflateStrategy;
  using mm::render::PngEncoder;
  using mm::render::PngFilter;
  const std::vector<mm::render::PngSettings> settings = {
      mm::render::kFramePng,
      mm::render::kLibpngLevel1Up,
      {PngEncoder::Libpng, 1, PngFilter::Sub, DeflateStrategy::Rle},
      {PngEncoder::Libpng, 6, PngFilter::All, DeflateStrategy::Default},
  };
  std::vector<std::uint8_t> png;
  for (size_t k = 0; k < frames.size(); ++k) {
    for (size_t s = 0; s < settings.size(); ++s) {
      mm::render::encode_png(frames[k].data(), kW, kH, png, settings[s]);
      const std::string path = (dir_ / ("f" + std::to_string(k) + "_" + std::to_string(s) + ".png")).string();
      mm::write_file_atomically(path.c_str(), png.data(), png.size());
      EXPECT_EQ(differing_pixels(mm::test::read_png(path), frames[k]), 0) << "frame " << k << ", setting " << s;
    }
  }
}

}  // namespace

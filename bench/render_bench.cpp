// Cost of one 1280x720 frame of the paper scenario: building the scene,
// drawing it with the GL 3.3 renderer on OSMesa (llvmpipe), reading the
// pixels back, and PNG-encoding them (render::kFramePng).
//
//   BM_Frame/scene_render_readback   everything but the encoding
//   BM_Frame/png_encode              the encoding alone
//   BM_Frame/all                     the three in sequence (mmsim-headless
//                                    render overlaps encoding with the next
//                                    frame on a second thread)
// Each iteration advances the sim by 1/30 s first (not timed), so the
// frames change as in a real render.
//
//   BM_Draw/WHAT                     the draw alone (build and read-back not
//                                    timed; one pixel read to wait for the
//                                    rasterizer), with all of the
//                                    scene, with one part switched off
//                                    (what each part costs llvmpipe), or
//                                    with nothing (the fixed cost)
//   BM_EncodePng/SETTINGS            one fixed frame (t = 1 s) encoded with
//                                    libpng at several filters and deflate
//                                    strategies, and with the frames' own
//                                    encoder; libpng_level1_up is what
//                                    frames were written with before,
//                                    frame_png what they are written with now
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/sim/simulation.hpp"
#include "offscreen/osmesa_context.hpp"
#include "render/gl.hpp"
#include "render/gl_renderer.hpp"
#include "render/png_encoder.hpp"
#include "scene/camera_fit.hpp"
#include "scene/history.hpp"
#include "scene/scene_builder.hpp"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

enum class Part { SceneRenderReadback, PngEncode, All };

// The paper scenario drawn at 1280x720: its run, its GL context and
// renderer, the history behind the trail and ghosts, the fitted camera.
struct PaperFrame {
  const mm::Scenario scenario = mm::load_scenario_arg("");
  mm::Simulation sim{scenario};
  mm::offscreen::OsMesaContext gl{kWidth, kHeight};
  mm::render::Renderer renderer;
  mm::scene::History history{scenario.sim.dt};
  const mm::scene::Camera camera = mm::scene::fit_camera(sim, kWidth, kHeight);
  mm::scene::Scene scene;

  PaperFrame() {
    renderer.init();
    history.record(sim);
  }
  // steps more steps of the run (from the start again at its end).
  void advance(int steps) {
    for (int k = 0; k < steps; ++k) {
      if (sim.time() >= scenario.sim.duration) sim.reset();
      sim.step();
      history.record(sim);
    }
  }
  void build(const mm::scene::SceneOptions& options) {
    mm::scene::build_scene(sim, history, nullptr, camera, options, scene);
  }
  void draw() { renderer.draw(scene, camera); }
};

constexpr int kStepsPerFrame = 33;  // about 1/30 s of the run at dt = 1 ms

void BM_Frame(benchmark::State& state, Part part) {
  PaperFrame f;
  const mm::scene::SceneOptions options;
  std::vector<std::uint8_t> pixels, png;
  for (auto _ : state) {
    state.PauseTiming();
    f.advance(kStepsPerFrame);
    if (part == Part::PngEncode) {
      f.build(options);
      f.draw();
      f.renderer.read_pixels(pixels);
    }
    state.ResumeTiming();
    if (part != Part::PngEncode) {
      f.build(options);
      f.draw();
      f.renderer.read_pixels(pixels);
    }
    if (part != Part::SceneRenderReadback) mm::render::encode_png(pixels.data(), kWidth, kHeight, png);
    benchmark::DoNotOptimize(png.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Draw(benchmark::State& state, mm::scene::SceneOptions options) {
  PaperFrame f;
  for (auto _ : state) {
    state.PauseTiming();
    f.advance(kStepsPerFrame);
    f.build(options);
    state.ResumeTiming();
    f.draw();
    // llvmpipe rasterizes on its own threads: wait for them by reading one
    // pixel. Not glFinish: OSMesa copies the whole colour buffer into its
    // client memory on every glFinish, 0.1-0.4 ms that a frame never pays
    // (render reads back with glReadPixels and never calls glFinish).
    std::uint8_t pixel[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    benchmark::DoNotOptimize(pixel[0]);
  }
}

mm::scene::SceneOptions without(bool mm::scene::SceneOptions::*part) {
  mm::scene::SceneOptions o;
  o.*part = false;
  return o;
}

mm::scene::SceneOptions without_text() {
  mm::scene::SceneOptions o;
  o.overlay = o.legend = o.scale_bar = false;
  return o;
}

// Every part off: the frame's clear and llvmpipe's fixed cost.
mm::scene::SceneOptions nothing() {
  mm::scene::SceneOptions o;
  for (bool mm::scene::SceneOptions::*part :
       {&mm::scene::SceneOptions::grid, &mm::scene::SceneOptions::scale_bar, &mm::scene::SceneOptions::world,
        &mm::scene::SceneOptions::path, &mm::scene::SceneOptions::target, &mm::scene::SceneOptions::trail,
        &mm::scene::SceneOptions::ghosts, &mm::scene::SceneOptions::ranges, &mm::scene::SceneOptions::ellipse,
        &mm::scene::SceneOptions::overlay, &mm::scene::SceneOptions::legend}) {
    o.*part = false;
  }
  return o;
}

// The paper scenario's frame at t = 1 s, as read back (RGBA, bottom up).
std::vector<std::uint8_t> frame_at_one_second() {
  PaperFrame f;
  while (f.sim.time() < 1.0) f.advance(1);
  f.build(mm::scene::SceneOptions{});
  f.draw();
  std::vector<std::uint8_t> pixels;
  f.renderer.read_pixels(pixels);
  return pixels;
}

void BM_EncodePng(benchmark::State& state, mm::render::PngSettings settings) {
  static const std::vector<std::uint8_t> pixels = frame_at_one_second();
  std::vector<std::uint8_t> png;
  for (auto _ : state) {
    mm::render::encode_png(pixels.data(), kWidth, kHeight, png, settings);
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(png.size());
}

using mm::render::DeflateStrategy;
using mm::render::PngEncoder;
using mm::render::PngFilter;
using mm::render::PngSettings;

}  // namespace

BENCHMARK_CAPTURE(BM_Draw, nothing, nothing())->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_Draw, all, mm::scene::SceneOptions{})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Draw, no_grid, without(&mm::scene::SceneOptions::grid))
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Draw, no_text_panels, without_text())
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Draw, no_trail, without(&mm::scene::SceneOptions::trail))
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Draw, no_ghosts, without(&mm::scene::SceneOptions::ghosts))
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_EncodePng, libpng_level1_up, mm::render::kLibpngLevel1Up)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodePng, libpng_level1_up_rle,
                  PngSettings{PngEncoder::Libpng, 1, PngFilter::Up, DeflateStrategy::Rle})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodePng, libpng_level1_sub_rle,
                  PngSettings{PngEncoder::Libpng, 1, PngFilter::Sub, DeflateStrategy::Rle})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodePng, libpng_level1_all,
                  PngSettings{PngEncoder::Libpng, 1, PngFilter::All, DeflateStrategy::Default})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodePng, frame_png, mm::render::kFramePng)->Unit(benchmark::kMillisecond);

// Process CPU time, since llvmpipe renders on threads of its own.
BENCHMARK_CAPTURE(BM_Frame, scene_render_readback, Part::SceneRenderReadback)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, png_encode, Part::PngEncode)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, all, Part::All)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();

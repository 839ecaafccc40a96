// mmsim-headless render on a cooperative scenario: the same frames, options
// and outputs as for one robot (render_command.cpp), drawn by
// build_coop_scene with the object from the Box2D world (CoopWorld).
// --panel and --plot show one robot's controller and are refused here.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "core/scenario/input_error.hpp"
#include "core/util/atomic_file.hpp"
#include "headless/coop_commands.hpp"
#include "headless/render/frame_sink.hpp"
#include "headless/render/osmesa_context.hpp"
#include "headless/render/output_dir.hpp"
#include "headless/render/render_options.hpp"
#include "headless/render/video_pipe.hpp"
#include "render/frames_manifest.hpp"
#include "render/gl_renderer.hpp"
#include "scene/coop_scene.hpp"
#include "world/coop_world.hpp"

namespace mm::cli {

namespace {

// frames.json has one mode per frame: e when every robot is in e, else the
// mode of the first robot that is not.
Mode frame_mode(const Run& sim) {
  for (int i = 0; i < sim.num_robots(); ++i) {
    if (sim.robot(i).mode().mode != Mode::E) return sim.robot(i).mode().mode;
  }
  return Mode::E;
}

}  // namespace

int render_coop(const Args& a, const RunSpec& scenario) {
  for (const Scenario& r : scenario.robots) show_warnings(r.warnings, a.has("strict"), "mmsim-headless");
  // The option reader needs only the shared [sim] keys.
  Scenario timing = scenario.robots.front();
  timing.sim = scenario.sim;
  const RenderOptions opt = read_render_options(a, timing);
  if (opt.panel) {
    throw InputError("--panel",
                     "option '--panel': the panel shows one robot's controller; it is not available "
                     "for a cooperative scenario (" +
                         scenario.source + ")");
  }
  if (!opt.plot_path.empty()) {
    throw InputError("--plot",
                     "option '--plot': the plot shows one robot's ||J+||; it is not available for a "
                     "cooperative scenario (" +
                         scenario.source + ")");
  }
  if (opt.resume) {
    throw InputError("--resume", "option '--resume': a cooperative render cannot resume yet; render " +
                                     scenario.source + " again from t = 0");
  }
  std::string ffmpeg;
  if (!opt.video_path.empty()) {
    ffmpeg = headless::find_ffmpeg();
    if (ffmpeg.empty()) {
      throw InputError("--video", "option '--video " + opt.video_path +
                                      "': ffmpeg is not on PATH; install it or leave out --video");
    }
  }

  Run sim(scenario);
  headless::OutputDir dir(opt.frames_dir);
  AtomicFile manifest_file(dir.file("frames.json"));
  std::unique_ptr<headless::VideoPipe> video;
  if (!opt.video_path.empty()) {
    video = std::make_unique<headless::VideoPipe>(ffmpeg, opt.video_path, opt.width, opt.height, opt.fps);
  }
  if (!opt.exact_steps) {
    std::cerr << "mmsim-headless: note: 1/fps is not a multiple of sim.dt = " << scenario.sim.dt
              << " s; each frame shows the nearest step (at most dt/2 away)\n";
  }

  headless::OsMesaContext gl(opt.width, opt.height);
  render::Renderer renderer;
  renderer.init();

  CoopWorld world(scenario);
  std::vector<scene::History> histories;
  for (int i = 0; i < sim.num_robots(); ++i) {
    histories.emplace_back(scenario.sim.dt);
    histories.back().record(sim.robot(i));
  }
  const scene::Camera camera = scene::fit_coop_camera(sim, opt.width, opt.height);
  scene::Scene frame_scene;

  render::FramesManifest manifest;
  manifest.fps = opt.fps;
  manifest.width = opt.width;
  manifest.height = opt.height;
  manifest.dt = scenario.sim.dt;
  manifest.scenario_name = scenario.name;
  manifest.scenario_source = scenario.source;
  manifest.camera = camera;
  manifest.frames.reserve(static_cast<std::size_t>(opt.frame_count));

  const auto wall0 = std::chrono::steady_clock::now();
  headless::FrameSink sink(dir.path(), opt.width, opt.height, video.get());
  for (long k = 0; k < opt.frame_count; ++k) {
    const long target = opt.step_of(k);
    while (sim.step_count() < target) {
      sim.step();
      world.advance(sim);
      for (int i = 0; i < sim.num_robots(); ++i) histories[static_cast<std::size_t>(i)].record(sim.robot(i));
      if (!sim.finite()) {
        std::cerr << "mmsim-headless: internal error: the state became non-finite at t = " << sim.time()
                  << " s\n";
        return 1;
      }
    }
    const BodyPose body = world.object_pose();
    const Pose2 object{body.position, body.angle};
    scene::build_coop_scene(sim, histories, &object, camera, frame_scene);
    renderer.draw(frame_scene, camera);
    std::vector<std::uint8_t>& pixels = sink.acquire();
    renderer.read_pixels(pixels);
    sink.submit();
    manifest.frames.push_back({k, static_cast<double>(k) / opt.fps, sim.step_count(), frame_mode(sim)});
  }
  sink.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (video) video->commit();
  manifest_file.stream() << render::manifest_json(manifest);
  manifest_file.commit();
  dir.keep();
  std::printf("frames written   %ld in %s (%dx%d, %g fps, t = 0 .. %g s, %d robots)\n", opt.frame_count,
              dir.path().c_str(), opt.width, opt.height, opt.fps,
              static_cast<double>(opt.frame_count - 1) / opt.fps, sim.num_robots());
  std::printf("wall time        %.2f s, %.2f ms per frame\n", wall_s,
              1e3 * wall_s / static_cast<double>(opt.frame_count));
  return 0;
}

}  // namespace mm::cli

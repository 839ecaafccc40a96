// mmsim-headless render [SCENARIO] --frames DIR [--fps 30] [--size 1280x720]
//   [--duration S] [--panel [--panel-sections LIST]] [--plot FILE.png] [--video FILE.mp4] [--resume]
//   [--set KEY=VALUE]...
//
// Runs the simulation (with its Box2D world) and writes one PNG per 1/fps of
// simulated time, from t = 0, rendered off-screen by OSMesa. One loop for
// any run: one robot, or robots that carry an object (then the scene is
// the cooperative one, and --plot has one block per robot). Every input is
// checked, and every output opened, before the first frame is rendered.
// frames.json is written at the start (complete: false), again with the
// finished frames if the run fails, and at the end (complete: true); with
// --resume the frames a failed run left are kept (offscreen/resume.hpp).
#include <malloc.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "core/io/run_loader.hpp"
#include "core/util/input_error.hpp"
#include "core/io/scenario_writer.hpp"
#include "core/sim/run.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/number_text.hpp"
#include "core/util/progress.hpp"
#include "headless/commands.hpp"
#include "offscreen/frame_sink.hpp"
#include "offscreen/finished_frames.hpp"
#include "render/frames_manifest.hpp"
#include "offscreen/osmesa_context.hpp"
#include "core/util/output_dir.hpp"
#include "frame/panel_hook.hpp"
#include "frame/run_frames.hpp"
#include "ui/panel.hpp"
#include "offscreen/plot.hpp"
#include "offscreen/plot_image.hpp"
#include "render_options.hpp"
#include "offscreen/resume.hpp"
#include "offscreen/video_pipe.hpp"
#include "render/gl_renderer.hpp"
#include "scene/camera.hpp"

namespace mm::headless {

using frame::make_panel_hook;
using frame::PanelHook;

namespace {

double process_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);  // every thread, llvmpipe's included
  const auto s = [](const timeval& tv) { return tv.tv_sec + 1e-6 * tv.tv_usec; };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

render::FramesManifest start_manifest(const RenderOptions& opt, const RunSpec& spec, const scene::Camera& camera) {
  render::FramesManifest m;
  m.fps = opt.fps;
  m.width = opt.width;
  m.height = opt.height;
  m.dt = spec.sim.dt;
  m.scenario_name = spec.name;
  m.scenario_source = spec.source;
  m.camera = camera;
  m.frames.reserve(static_cast<size_t>(opt.frame_count));
  m.complete = false;
  std::string sections;
  for (const std::string& name : opt.panel_sections) sections += (sections.empty() ? "" : ",") + name;
  m.render = render::RenderKey{opt.duration, opt.panel, sections, offscreen::text_digest(run_to_toml(spec))};
  return m;
}

// Per frame [ms]: PNG is the worker's time, simulation the stepping; the
// rest (scene, GL in llvmpipe's threads, read back) is the rendering.
void print_summary(const RenderOptions& opt, long first_frame, double wall_s, double cpu_s, double png_cpu_s,
                   double sim_cpu_s) {
  const double n = static_cast<double>(std::max(1L, opt.frame_count - first_frame));
  if (first_frame > 0) {
    std::printf("resumed          frames 0 .. %ld were already complete\n", first_frame - 1);
  }
  const double cpu_ms = 1e3 * cpu_s / n, png_ms = 1e3 * png_cpu_s / n, sim_ms = 1e3 * sim_cpu_s / n;
  const std::string where = opt.frames_dir.empty() ? "the video only" : opt.frames_dir;
  std::printf("frames written   %ld in %s (%dx%d, %g fps, t = 0 .. %g s)\n", opt.frame_count - first_frame,
              where.c_str(), opt.width, opt.height, opt.fps, static_cast<double>(opt.frame_count - 1) / opt.fps);
  std::printf("wall time        %.2f s, %.2f ms per frame\n", wall_s, 1e3 * wall_s / n);
  std::printf("cpu time         %.2f ms per frame: render %.2f, PNG %.2f, simulation %.2f\n", cpu_ms,
              cpu_ms - png_ms - sim_ms, png_ms, sim_ms);
  if (!opt.plot_path.empty()) std::printf("plot             %s\n", opt.plot_path.c_str());
  if (!opt.video_path.empty()) std::printf("video            %s\n", opt.video_path.c_str());
}

}  // namespace

int render_command(const std::vector<std::string>& argv) {
  // llvmpipe frees its per-frame bins and vertex buffers after every frame
  // and allocates them again for the next; by default glibc hands the freed
  // memory back to the kernel (trimming the heap, unmapping large blocks),
  // so every frame page-faults it in, zeroed, anew (about 70 faults and
  // 1 ms of CPU a frame at 1280x720). Keep it instead: a render's own
  // footprint is bounded (the frame buffers and Mesa's), so nothing grows.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);   // [bytes] blocks below this come from the heap
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // [bytes] free heap top kept up to this
  const Args a = parse_args(argv, kRenderValueOptions, kRenderFlagOptions);
  const RunSpec spec = load_run_arg(a.scenario, a.sets);
  show_warnings(spec.warnings, a.has("strict"), "mmsim-headless");
  const RenderOptions opt = read_render_options(a, spec.sim);

  // The one loop body (core/sim/stepper.hpp), with the Box2D world plugged
  // in, drawn frame by frame (frame/run_frames.hpp).
  frame::RunFrames frames(spec, opt.width, opt.height, opt.panel);
  Run& run = frames.run();
  PanelHook panel;
  if (opt.panel) {
    panel = make_panel_hook(run, opt.print_items, opt.panel_sections);
    if (!panel) throw InputError("--panel", "option '--panel': the panel is not built in");
  }
  std::string ffmpeg;
  if (!opt.video_path.empty()) {
    // A format this ffmpeg cannot write is refused now, not after the run.
    ffmpeg = offscreen::find_ffmpeg();
    if (const std::string why = offscreen::video_encoder_refusal(ffmpeg, opt.video_path); !why.empty()) {
      throw InputError("--video", "option '--video " + opt.video_path + "': " + why +
                                      (ffmpeg.empty() ? ", or leave out --video" : ""));
    }
  }

  // Outputs, in the order they are checked; each removes itself on failure.
  std::optional<OutputDir> dir;  // none: --video alone
  if (!opt.frames_dir.empty()) dir.emplace(opt.frames_dir);
  std::unique_ptr<AtomicFile> plot_file;
  if (!opt.plot_path.empty()) plot_file = std::make_unique<AtomicFile>(opt.plot_path);
  std::unique_ptr<offscreen::VideoPipe> video;
  if (!opt.video_path.empty()) {
    video = std::make_unique<offscreen::VideoPipe>(ffmpeg, opt.video_path, opt.width, opt.height, opt.fps);
  }
  // The default 30 fps never divides dt = 1 ms: frames.json records the step
  // each frame shows, so the note is for an --fps the user chose.
  if (!opt.exact_steps && a.has("fps")) {
    std::cerr << "mmsim-headless: note: 1/fps is not a multiple of sim.dt = " << spec.sim.dt
              << " s; each frame shows the nearest step (at most dt/2 away)\n";
  }

  offscreen::OsMesaContext gl(opt.width, opt.height);
  // The panel's GL objects live in gl's context: free them while it is current.
  struct ReleasePanelFirst {
    PanelHook& hook;
    ~ReleasePanelFirst() { hook = nullptr; }
  } release_panel_first{panel};
  render::Renderer renderer;
  renderer.init();

  std::vector<offscreen::PlotSeries> series(plot_file ? run.num_robots() : 0);
  const auto record = [&](const Run& r) {
    for (std::size_t i = 0; i < series.size(); ++i) series[i].record(r.robot(static_cast<int>(i)));
  };

  render::FramesManifest manifest = start_manifest(opt, spec, frames.camera());
  const long first_frame = opt.resume ? offscreen::resumable_frames(dir->path(), manifest, opt.frame_count) : 0;
  if (dir && first_frame == 0) offscreen::save_manifest(dir->file("frames.json"), manifest);  // checks the dir
  for (offscreen::PlotSeries& s : series) s.reserve(static_cast<size_t>(opt.step_of(opt.frame_count - 1)) + 1);
  record(run);

  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  double sim_cpu_s = 0.0;  // stepping the sim, the world and the history
  offscreen::FrameSink sink(dir ? dir->path() : std::string(), opt.width, opt.height, video.get(), first_frame);
  std::optional<offscreen::FinishedFramesGuard> keep_finished;
  if (dir) keep_finished.emplace(dir->path(), manifest, sink, video == nullptr);
  Progress progress = Progress::for_stderr("render", opt.frame_count);
  for (long k = 0; k < opt.frame_count; ++k) {
    const long target = opt.step_of(k);
    const double sim0 = thread_cpu_seconds();
    if (!frames.advance_to(target, series.empty() ? std::function<void(const Run&)>() : record)) {
      std::cerr << "mmsim-headless: internal error: the state became non-finite by t = " << run.time() << " s\n";
      return 1;
    }
    sim_cpu_s += thread_cpu_seconds() - sim0;
    manifest.frames.push_back({k, static_cast<double>(k) / opt.fps, run.step_count(), run.headline_mode()});
    if (k < first_frame && !panel) continue;  // already on disk
    frames.draw(renderer);
    // The panel keeps plots and layout from frame to frame: it draws the
    // frames already on disk too, so that the next ones come out the same.
    if (panel) panel(opt.width, opt.height);
    if (k < first_frame) continue;
    std::vector<std::uint8_t>& pixels = sink.acquire();
    renderer.read_pixels(pixels);
    sink.submit();
    progress.update(k + 1);
  }
  sink.finish();
  progress.finish(opt.frame_count);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = process_cpu_seconds() - cpu0;

  if (video) video->commit();
  if (plot_file) {
    offscreen::PlotInfo info{spec.name, {}, opt.duration};
    for (const RobotSpec& robot : spec.robots) info.robots.push_back(robot.controller);
    offscreen::write_png(*plot_file, offscreen::plot_png(gl, renderer, series, info));
  }
  if (dir) {
    manifest.complete = true;
    offscreen::save_manifest(dir->file("frames.json"), manifest);
    keep_finished->dismiss();
    dir->keep();
  }

  print_summary(opt, first_frame, wall_s, cpu_s, sink.worker_cpu_seconds(), sim_cpu_s);
  return 0;
}

}  // namespace mm::headless

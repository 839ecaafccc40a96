// mmsim.render: one frame as mmsim-headless render draws it (OSMesa, the
// same scene, camera and panel), as an H x W x 3 uint8 array; and
// mmsim.animate: a run's frames piped to ffmpeg, as render --video does.
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "core/util/input_error.hpp"
#include "frame/panel_hook.hpp"
#include "frame/run_frames.hpp"
#include "offscreen/video_pipe.hpp"
#include "offscreen/osmesa_context.hpp"
#include "render/gl_renderer.hpp"
#include "scene/run_scene.hpp"
#include "scene/switching_plots.hpp"
#include "ui/panel.hpp"
#include "world/run_world.hpp"

namespace mm::py {

namespace {

constexpr int kMinSide = 8, kMaxSide = 8192;  // [px], as render --size

// One GL context and renderer for the process, made on the first render:
// compiling the shaders and uploading the font cost more than a frame.
struct Gl {
  offscreen::OsMesaContext context{kMinSide, kMinSide};
  render::Renderer renderer;
  Gl() { renderer.init(); }
};

Gl& gl() {
  static Gl* instance = new Gl();  // never destroyed: Mesa may be gone at exit
  return *instance;
}

// Draws run (whose histories and world are given) into a width x height
// frame: the camera fitted to the run at t = 0 (start), as render does.
pyb::array draw(const Run& run, const Run& start, const std::vector<scene::History>& histories,
                const WorldSnapshot* snapshot, const Pose2* object, int width, int height, bool panel,
                const std::vector<std::string>& sections) {
  std::vector<std::uint8_t> rgba;
  {
    Gl& g = gl();
    g.context.resize(width, height);
    const scene::Camera camera = frame::frame_camera(start, width, height, panel);
    scene::Scene frame;
    scene::build_run_scene(run, histories, snapshot, object, camera, scene::SceneOptions{}, frame);
    g.renderer.draw(frame, camera);
    if (panel) {
      frame::PanelHook hook = frame::make_panel_hook(run, {}, sections);
      if (!hook) throw InputError("panel", "render(panel=True): the panel is not built in");
      hook(width, height);
    }  // the panel's GL objects are freed here, with the context current
    g.renderer.read_pixels(rgba);
  }
  // GL's rows run bottom to top; an image's top to bottom. Alpha is dropped.
  pyb::array_t<std::uint8_t> out({height, width, 3});
  std::uint8_t* dst = out.mutable_data();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
    for (int x = 0; x < width; ++x, src += 4, dst += 3) std::memcpy(dst, src, 3);
  }
  return out;
}

// panel_sections=None is the default panel; a list (or "a,b") names the
// sections drawn, as render --panel-sections.
std::vector<std::string> check_sections(const std::optional<std::vector<std::string>>& sections, bool panel) {
  if (!sections) return {};
  std::string given;
  for (const std::string& name : *sections) given.append(given.empty() ? "'" : ", '").append(name).append("'");
  const auto refuse = [&](const std::string& rule) {
    throw InputError("panel_sections", "render(panel_sections=[" + given + "]): " + rule);
  };
  if (!panel) refuse("chooses the panel's sections, so it needs panel=True");
  if (const std::string rule = ui::panel_sections_rule(*sections); !rule.empty()) refuse(rule);
  return *sections;
}

void check_size(int width, int height) {
  if (width < kMinSide || width > kMaxSide || height < kMinSide || height > kMaxSide) {
    throw InputError("size", "size (" + std::to_string(width) + ", " + std::to_string(height) +
                                 "): each side must be " + std::to_string(kMinSide) + " to " +
                                 std::to_string(kMaxSide) + " px");
  }
}

// A video of the run of s: frame k at step round(k / (fps dt)), k = 0 ..
// floor(duration fps), as render --video (headless/render_options.cpp).
// Returns the number of frames.
long animate(const PyScenario& s, const std::string& path, int width, int height, double fps, double duration,
             bool panel) {
  const std::string call = "animate(..., '" + path + "')";
  check_size(width, height);
  if (const std::string why = offscreen::video_format_refusal(path); !why.empty()) {
    throw InputError("path", call + ": " + why);
  }
  const offscreen::VideoFormat& format = *offscreen::video_format(path);
  if (format.even_size && (width % 2 != 0 || height % 2 != 0)) {
    throw InputError("size", call + ": size (" + std::to_string(width) + ", " + std::to_string(height) + "): " +
                                 format.extension + " (yuv420p) needs an even width and height; a .gif takes any");
  }
  const double steps_per_frame = 1.0 / (fps * s.spec.sim.dt);
  if (!(fps > 0.0) || steps_per_frame < 1.0 - 1e-9) {
    throw InputError("fps", call + ": fps must be > 0 and at most 1/dt = " + std::to_string(1.0 / s.spec.sim.dt));
  }
  if (!(duration > 0.0) || duration / s.spec.sim.dt > 1e9) {
    throw InputError("duration", call + ": duration must be > 0 s and at most 1e9 steps of sim.dt");
  }
  const std::string ffmpeg = offscreen::find_ffmpeg();
  if (const std::string why = offscreen::video_encoder_refusal(ffmpeg, path); !why.empty()) {
    throw InputError("path", call + ": " + why);
  }
  const long count = static_cast<long>(std::floor(duration * fps + 1e-9)) + 1;
  pyb::gil_scoped_release unlocked;  // no Python object is touched below
  Gl& g = gl();
  g.context.resize(width, height);
  frame::RunFrames frames(s.spec, width, height, panel);
  frame::PanelHook hook;
  if (panel) {
    hook = frame::make_panel_hook(frames.run(), {}, {});
    if (!hook) throw InputError("panel", call + ": the panel is not built in");
  }
  // The panel's GL objects are freed before the context moves on.
  struct ReleaseHook {
    frame::PanelHook& hook;
    ~ReleaseHook() { hook = nullptr; }
  } release{hook};
  offscreen::VideoPipe video(ffmpeg, path, width, height, fps);
  std::vector<std::uint8_t> rgba;
  for (long k = 0; k < count; ++k) {
    if (!frames.advance_to(std::lround(static_cast<double>(k) * steps_per_frame))) {
      throw std::runtime_error(
          call + ": internal error: the state became non-finite by t = " + std::to_string(frames.run().time()) + " s");
    }
    frames.draw(g.renderer);
    if (hook) hook(width, height);
    g.renderer.read_pixels(rgba);
    video.write_frame(rgba.data());
  }
  video.commit();
  return count;
}

}  // namespace

void bind_render(pyb::module_& m) {
  // The switching plots' table (scene/switching_plots.hpp), for mmsim.plot:
  // per plot its trace column, title and lines (value, dashed, reference,
  // label), from robot's thresholds.
  m.def(
      "_switching_plots",
      [](const PyScenario& s, int robot) {
        if (robot < 0 || robot >= s.spec.num_robots()) {
          throw InputError("robot", "robot = " + std::to_string(robot) + ": the scenario has robots 0 to " +
                                        std::to_string(s.spec.num_robots() - 1));
        }
        pyb::list out;
        for (const scene::SwitchingPlot& p :
             scene::switching_plots(s.spec.robots[static_cast<std::size_t>(robot)].controller)) {
          const char* column = p.quantity == scene::PlotQuantity::Jpinv   ? "jpinv"
                               : p.quantity == scene::PlotQuantity::DFeas ? "d_feas"
                                                                          : "align";
          pyb::list lines;
          for (const scene::PlotLine& l : p.lines)
            lines.append(pyb::make_tuple(l.value, l.dashed, l.reference, l.label));
          out.append(pyb::make_tuple(column, p.title, lines));
        }
        return out;
      },
      pyb::arg("scenario"), pyb::arg("robot"));
  m.def("_animate", &animate, pyb::arg("scenario"), pyb::arg("path"), pyb::arg("width"), pyb::arg("height"),
        pyb::arg("fps"), pyb::arg("duration"), pyb::arg("panel"));
  m.def(
      "_render_scenario",
      [](const PyScenario& s, int width, int height, bool panel,
         const std::optional<std::vector<std::string>>& panel_sections) {
        check_size(width, height);
        const std::vector<std::string> sections = check_sections(panel_sections, panel);
        // The frame at t = 0, as render's first frame.
        Run run(s.spec);
        RunWorld world(s.spec);
        std::vector<scene::History> histories;
        for (int i = 0; i < run.num_robots(); ++i) {
          histories.emplace_back(s.spec.sim.dt);
          histories.back().record(run.robot(i));
        }
        const std::optional<WorldSnapshot> snapshot = world.snapshot();
        const std::optional<Pose2> object = world.object_pose();
        return draw(run, run, histories, snapshot ? &*snapshot : nullptr, object ? &*object : nullptr, width, height,
                    panel, sections);
      },
      pyb::arg("scenario"), pyb::arg("width"), pyb::arg("height"), pyb::arg("panel"), pyb::arg("panel_sections"));
  m.def(
      "_render_simulation",
      [](const PySimulation& s, int width, int height, bool panel,
         const std::optional<std::vector<std::string>>& panel_sections) {
        check_size(width, height);
        const std::vector<std::string> sections = check_sections(panel_sections, panel);
        const Run& run = s.monitored().run();
        const Run start(s.spec());
        // Without props and walls nothing in the world moves on its own, so
        // a world put at the current pose shows what render's would.
        std::optional<World> fresh;
        const World* world = s.monitored().world();
        if (!world) {
          fresh.emplace(run.robot(0).robot_spec(), run.spec().world);
          fresh->reset(run.robot(0));
          world = &*fresh;
        }
        const WorldSnapshot snapshot = world->snapshot();
        return draw(run, start, s.histories(), &snapshot, nullptr, width, height, panel, sections);
      },
      pyb::arg("simulation"), pyb::arg("width"), pyb::arg("height"), pyb::arg("panel"), pyb::arg("panel_sections"));
}

}  // namespace mm::py

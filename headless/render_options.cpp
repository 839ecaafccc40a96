#include "render_options.hpp"

#include <cmath>
#include <cstdlib>

#include "core/util/input_error.hpp"
#include "offscreen/video_pipe.hpp"
#include "ui/panel.hpp"

namespace mm::headless {

namespace {

constexpr int kMinSide = 8, kMaxSide = 8192;  // [px]; OSMesa's limit is 16384

// "switching,joints" -> the sections' names, each known and given once.
std::vector<std::string> read_panel_sections(const std::string& list, bool panel) {
  const auto refuse = [&](const std::string& rule) {
    throw InputError("--panel-sections", "option '--panel-sections " + list + "': " + rule);
  };
  if (!panel) refuse("chooses the panel's sections, so it needs --panel");
  std::vector<std::string> names;
  for (std::size_t from = 0;;) {
    const std::size_t comma = list.find(',', from);
    names.push_back(list.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (const std::string rule = ui::panel_sections_rule(names); !rule.empty()) refuse(rule);
  return names;
}

}  // namespace

const std::vector<std::string> kRenderValueOptions = {"frames", "fps",   "size",       "duration",
                                                      "plot",   "video", "print-item", "panel-sections"};
const std::vector<std::string> kRenderFlagOptions = {"panel", "resume"};

long RenderOptions::step_of(long k) const { return std::lround(static_cast<double>(k) * steps_per_frame); }

std::string read_plot_path(const Args& a) {
  const std::string path = a.get("plot", "");
  if (a.has("plot") && path.empty())
    throw InputError("--plot", "option '--plot' needs a file name, e.g. --plot run.png");
  return path;
}

RenderOptions read_render_options(const Args& a, const SimParams& sim) {
  RenderOptions o;
  // Frames, a video, or both: --video alone writes no PNG files.
  if (a.has("frames") && a.get("frames", "").empty()) {
    throw InputError("--frames", "option '--frames' needs a directory, e.g. --frames frames");
  }
  if (!a.has("frames") && !a.has("video")) {
    throw InputError("--frames", "option '--frames DIR' or '--video FILE' is required: where the frames go");
  }
  o.frames_dir = a.get("frames", "");
  o.fps = a.get_positive("fps", 30.0);
  if (a.has("size")) parse_size(a.get("size", ""), kMinSide, kMaxSide, o.width, o.height);
  o.duration = a.get_positive("duration", sim.duration);
  o.panel = a.has("panel");
  o.print_items = a.print_items;
  if (!o.print_items.empty() && !o.panel) {
    throw InputError("--print-item",
                     "option '--print-item " + o.print_items.front() + "': names a panel field, so it needs --panel");
  }
  if (a.has("panel-sections")) o.panel_sections = read_panel_sections(a.get("panel-sections", ""), o.panel);
  o.plot_path = read_plot_path(a);
  o.video_path = a.get("video", "");
  if (a.has("video") && o.video_path.empty()) {
    throw InputError("--video", "option '--video' needs a file name, e.g. --video run.mp4");
  }
  const offscreen::VideoFormat* format = nullptr;
  if (!o.video_path.empty()) {
    if (const std::string why = offscreen::video_format_refusal(o.video_path); !why.empty()) {
      throw InputError("--video", "option '--video " + o.video_path + "': " + why);
    }
    format = offscreen::video_format(o.video_path);
  }
  o.resume = a.has("resume");
  if (o.resume && !o.video_path.empty()) {
    throw InputError("--resume",
                     "option '--resume' cannot be combined with '--video': a video "
                     "cannot be continued; encode the frames afterwards instead");
  }
  if (o.resume && o.frames_dir.empty()) {
    throw InputError("--resume", "option '--resume' continues the frames in '--frames DIR', which is not given");
  }
  if (format && format->even_size && (o.width % 2 != 0 || o.height % 2 != 0)) {
    throw InputError("--size", "option '--size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                   "': --video " + format->extension +
                                   " (yuv420p) needs an even width and height; a .gif takes any");
  }

  const double dt = sim.dt;
  o.steps_per_frame = 1.0 / (o.fps * dt);
  if (o.steps_per_frame < 1.0 - 1e-9) {
    throw InputError("--fps", "option '--fps " + a.get("fps", "30") + "': more frames than sim steps; at most 1/dt = " +
                                  std::to_string(1.0 / dt) + " frames per second");
  }
  o.exact_steps = std::abs(o.steps_per_frame - std::round(o.steps_per_frame)) <= 1e-9 * o.steps_per_frame;
  o.frame_count = static_cast<long>(std::floor(o.duration * o.fps + 1e-9)) + 1;
  return o;
}

}  // namespace mm::headless

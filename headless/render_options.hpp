// The options of `mmsim-headless render`, read and checked before anything
// is written or rendered. Errors are InputError naming the option.
#pragma once

#include <string>
#include <vector>

#include "core/spec/scenario.hpp"
#include "cli/cli_args.hpp"
#include "commands.hpp"

namespace mm::headless {

struct RenderOptions {
  std::string frames_dir;
  double fps = 30.0;
  int width = 1280, height = 720;  // [px]
  double duration = 0.0;           // [s]
  bool panel = false;
  // --print-item KEY: where the panel draws field KEY (or section.NAME, or
  // panel.end, where its content ends) in the first frame, on stdout.
  std::vector<std::string> print_items;
  // --panel-sections a,b,...: the panel sections drawn, open, by name
  // (ui/panel.hpp, kPanelSections), in the order given; empty: the default.
  std::vector<std::string> panel_sections;
  std::string plot_path;   // "" without --plot
  std::string video_path;  // "" without --video
  bool resume = false;     // keep the valid frames already in frames_dir

  // Frames at t_k = k / fps for k = 0 .. frame_count - 1, t_k <= duration.
  long frame_count = 0;
  double steps_per_frame = 0.0;  // 1 / (fps dt); frame k shows step round(k * this)
  bool exact_steps = true;       // steps_per_frame is a whole number (within 1e-9)
  long step_of(long k) const;
};

extern const std::vector<std::string> kRenderValueOptions;
extern const std::vector<std::string> kRenderFlagOptions;

RenderOptions read_render_options(const Args& a, const SimParams& sim);

// --plot FILE (run and render): the chart's file, "" without --plot;
// refused when given empty.
std::string read_plot_path(const Args& a);

}  // namespace mm::headless

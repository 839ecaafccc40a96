#include "app/coop_window.hpp"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/capture.hpp"
#include "app/coop_app_state.hpp"
#include "app/frame_stats.hpp"
#include "app/help_overlay.hpp"
#include "app/imgui_layer.hpp"
#include "app/input.hpp"
#include "app/input_echo.hpp"
#include "app/panel_dock.hpp"
#include "app/sim_clock.hpp"
#include "app/view.hpp"
#include "app/window.hpp"
#include "headless/cli_args.hpp"
#include "core/scenario/input_error.hpp"
#include "render/gl_renderer.hpp"
#include "scene/coop_scene.hpp"

namespace mm::app {

namespace {

using Clock = std::chrono::steady_clock;

// Options that act on one robot's controller or panel.
void refuse_single_robot_options(const AppArgs& args, const CoopScenario& scenario) {
  const auto refuse = [&](const char* option, const char* what) {
    throw InputError(option, std::string("option '") + option + "': " + what +
                                 "; it is not available for a cooperative scenario (" + scenario.source + ")");
  };
  if (!args.record_dir.empty()) refuse("--record", "the recording's frames.json follows one robot's controller");
  if (args.print_target_pixel) refuse("--print-target-pixel", "a cooperative run has no draggable target");
  if (!args.print_item.empty()) refuse("--print-item", "the cooperative panel has no parameter fields");
  if (!args.dump_params_path.empty()) refuse("--dump-params-on-exit", "scenarios are written for one robot");
}

// Runs the steps this frame owes, within the clock's wall-time budget
// (as advance_sim in run_window.cpp, through SimClock::pay). exit_steps < 0: no --exit-after.
void advance(CoopAppState& app, SimClock& clock, double wall_dt, long exit_steps) {
  if (app.panel.paused || app.halted) {
    clock.clear();
    if (app.step_requested) app.step();
  } else {
    const long limit = exit_steps >= 0 ? std::max(0L, exit_steps - app.sim.step_count()) : -1;
    clock.pay(wall_dt, app.panel.speed, limit, [&] {
      app.step();
      return !app.halted;
    });
  }
  app.step_requested = false;
  app.panel.sim_lagging = clock.lagging();
}

void apply(const ui::PanelRequests& r, CoopAppState& app) {
  if (r.toggle_pause) app.panel.paused = !app.panel.paused;
  if (r.step) {
    app.panel.paused = true;
    app.step_requested = true;
  }
  if (r.reset) {
    app.reset();
    app.panel.status = "reset to t = 0";
  }
}

// F12: the frame just drawn, scene and panel. A failure goes to the status line.
void take_screenshot(CoopAppState& app, int width, int height, std::vector<std::uint8_t>& scratch) {
  if (!app.screenshot_requested) return;
  app.screenshot_requested = false;
  const std::string name = next_screenshot_name();
  try {
    save_framebuffer(name, width, height, scratch);
    app.panel.status = "saved " + name;
  } catch (const std::exception& e) {
    app.panel.status = std::string("screenshot failed: ") + e.what();
  }
}

}  // namespace

int run_coop_window(const AppArgs& args, const CoopScenario& scenario) {
  refuse_single_robot_options(args, scenario);
  for (const CoopRobot& r : scenario.robots) cli::show_warnings(r.scenario.warnings, args.strict, "mmsim");
  CoopAppState app(scenario);
  app.panel.paused = args.paused;
  if (!args.trace_path.empty()) app.open_trace(args.trace_path);
  const double dt = scenario.sim.dt;
  const long exit_steps = args.exit_after > 0 ? std::lround(args.exit_after / dt) : -1;

  Window window("mmsim - " + scenario.name, args.width, args.height);
  ImGuiLayer gui(window);
  render::Renderer renderer;
  renderer.init();

  View view = current_view(window, app.panel_visible);
  app.fit_camera(view.width, view.height, view.panel_px);

  Input input;
  InputEcho echo(args.echo_input);
  PanelDock dock;
  FrameStats stats;
  SimClock clock(dt);
  scene::Scene scene;
  std::vector<std::uint8_t> pixels;
  Clock::time_point last = Clock::now();
  double wall_dt = 0.0;
  std::string exit_error;

  while (true) {
    SDL_Event event;
    gui.begin_events();
    while (SDL_PollEvent(&event)) {
      gui.process(event);
      if (event.type == SDL_QUIT) app.quit = true;
      input.handle(event, gui, view, app);
      echo.event(event);
    }
    advance(app, clock, wall_dt, exit_steps);
    const bool finished = exit_steps >= 0 && app.sim.step_count() >= exit_steps;

    const View before = view;
    view = current_view(window, app.panel_visible);
    if (!app.view_moved && !app.follow && (view.width != before.width || view.height != before.height)) {
      app.fit_camera(view.width, view.height, view.panel_px);  // a resize reframes an untouched view
    }
    app.camera.width = view.width;
    app.camera.height = view.height;
    if (app.follow) app.track_robot(view.panel_px);
    const Pose2 object = app.object_pose();
    scene::build_coop_scene(app.sim, app.histories, &object, app.camera, scene);
    renderer.draw(scene, app.camera);

    gui.new_frame();
    if (app.panel_visible) {
      const ImGuiIO& io = ImGui::GetIO();
      dock.update(io.DisplaySize.x, io.DisplaySize.y);
      apply(ui::draw_coop_panel(app.sim, app.panel, panel_width(static_cast<int>(io.DisplaySize.x)),
                                io.DisplaySize.y),
            app);
    }
    draw_help_overlay(input.help_visible(), view, Scope::Coop);
    gui.render();

    take_screenshot(app, view.width, view.height, pixels);
    if (finished) app.quit = true;
    if (app.quit && !args.screenshot_path.empty()) {
      try {
        save_framebuffer(args.screenshot_path, view.width, view.height, pixels);
      } catch (const std::exception& e) {
        exit_error = e.what();  // reported after the trace is safe
      }
    }
    window.swap();
    echo.status(app.panel.status);
    echo.flush();

    const Clock::time_point now = Clock::now();
    wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;
    stats.add(wall_dt);
    app.panel.frame_ms += 0.1 * (1e3 * wall_dt - app.panel.frame_ms);  // smoothed over ~10 frames
    if (app.quit) break;
  }
  app.commit_trace();
  stats.print(stderr);
  if (!exit_error.empty()) {
    std::fprintf(stderr, "mmsim: error: --screenshot-on-exit %s: %s\n", args.screenshot_path.c_str(),
                 exit_error.c_str());
    return 2;
  }
  return 0;
}

}  // namespace mm::app

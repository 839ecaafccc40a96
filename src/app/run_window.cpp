#include "app/run_window.hpp"

#include "core/sim/summary_format.hpp"

#include <SDL.h>
#include <unistd.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include "app/app_state.hpp"
#include "app/capture.hpp"
#include "app/frame_stats.hpp"
#include "app/help_overlay.hpp"
#include "app/imgui_layer.hpp"
#include "app/input.hpp"
#include "app/input_echo.hpp"
#include "app/item_probe.hpp"
#include "app/panel_actions.hpp"
#include "app/panel_dock.hpp"
#include "app/scenario_file.hpp"
#include "app/session_file.hpp"
#include "app/sim_clock.hpp"
#include "app/view.hpp"
#include "app/window.hpp"
#include "cli/cli_args.hpp"
#include "core/io/run_loader.hpp"
#include "core/io/scenario_loader.hpp"
#include "render/gl_renderer.hpp"
#include "core/util/input_error.hpp"
#include "scene/run_scene.hpp"

namespace mm::app {

namespace {

using Clock = std::chrono::steady_clock;

// Runs the steps this frame owes, within the clock's wall-time budget.
// exit_steps < 0: no --exit-after.
void advance_sim(AppState& app, SimClock& clock, SimClock& props_clock, double wall_dt, long exit_steps) {
  const double dt = app.run().spec().sim.dt;
  if (app.panel.paused || app.halted) {
    clock.clear();
    if (app.step_requested) app.step();
    // Props still settle, and follow the mouse joint, while the robot holds still.
    const long due = props_clock.advance(wall_dt, 1.0);
    if (World* world = app.world().single()) {
      for (long i = 0; i < due; ++i) world->step_only(dt);
    }
  } else {
    const long limit = exit_steps >= 0 ? std::max(0L, exit_steps - app.run().step_count()) : -1;
    clock.pay(wall_dt, app.panel.speed, limit, [&] {
      app.step();
      return !app.halted && !app.panel.paused;  // paused: at T (app_state.cpp)
    });
    props_clock.clear();
  }
  app.step_requested = false;
  app.panel.sim_lagging = clock.lagging();
}

// Until the first drag, one line beside the target says that it can be
// dragged (it takes no input: a press on the target goes through). Noted
// as the item hint.target for the scripted tests.
void draw_target_hint(AppState& app, const View& view) {
  if (app.target_dragged || !app.single_robot()) return;
  const Vec2 px = app.camera.to_pixels(app.run().robot(0).reference().p);
  const ImVec2 at(static_cast<float>(px.x() / view.scale.x()) + 14.0f,
                  static_cast<float>(px.y() / view.scale.y()) + 10.0f);
  ImGui::SetNextWindowPos(at, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("##target_hint", nullptr, flags)) {
    ImGui::TextUnformatted("drag the red target (F1: what the scene shows)");
    if (app.panel.item_rects != nullptr) {
      const ImVec2 a = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
      (*app.panel.item_rects)["hint.target"] = ui::ItemRect{a.x, a.y, a.x + size.x, a.y + size.y};
    }
  }
  ImGui::End();
}

void print_camera(const AppState& app, const View& view) {
  const scene::Camera& c = app.camera;
  const Vec2 target_px = c.to_pixels(app.run().robot(0).reference().p);
  std::printf("mmsim: camera center %.9g %.9g ppm %.9g viewport %d %d scale %.9g %.9g\n", c.center.x(), c.center.y(),
              c.pixels_per_meter, c.width, c.height, view.scale.x(), view.scale.y());
  std::printf("mmsim: target at pixel %.2f %.2f\n", target_px.x() / view.scale.x(), target_px.y() / view.scale.y());
  std::fflush(stdout);
}

}  // namespace

int run_window(const AppArgs& args) {
  // What an unclean exit of an earlier window left (app/session_file.hpp).
  SessionFile session(state_dir(), static_cast<long>(::getpid()));
  const std::optional<std::string> orphan = orphaned_session(state_dir(), session.path());
  if (args.restore && !orphan) {
    throw InputError("--restore", "option '--restore': no window left its parameters in " +
                                      (state_dir().empty() ? std::string("the state folder (no HOME)") : state_dir()) +
                                      ": each one that exits cleanly removes its own");
  }
  const RunSpec spec = load_run_arg(args.restore ? *orphan : args.scenario, args.sets);
  if (spec.cooperative() && args.print_target_pixel) {
    throw InputError("--print-target-pixel",
                     "option '--print-target-pixel': a cooperative run (" + spec.source + ") has no draggable target");
  }
  cli::show_warnings(spec.warnings, args.strict, "mmsim");
  AppState app(spec, args.scenario);
  app.pause_at_end = args.exit_after <= 0;
  app.panel.status = "opened " + spec.source;  // the file a name resolved to
  if (args.restore) {
    std::error_code ec;
    std::filesystem::remove(*orphan, ec);  // now this window's to keep
    app.panel.status = "restored the last session's parameters from " + *orphan;
    session.save(text_in_force(app.run()));
  } else if (orphan) {
    app.panel.restore_path = *orphan;
    app.panel.status = "the last window did not exit cleanly; its parameters are in " + *orphan +
                       ": Restore (under Scenario and recording) or mmsim --restore opens them";
  }
  app.panel.paused = args.paused;
  if (!args.trace_path.empty()) app.open_trace(args.trace_path);
  const double dt = spec.sim.dt;

  Window window("mmsim - " + spec.name, args.width, args.height);
  ImGuiLayer gui(window);
  render::Renderer renderer;
  renderer.init();

  View view = current_view(window, app.panel_visible);
  app.fit_camera(view.width, view.height, view.panel_px);
  if (args.print_target_pixel) print_camera(app, view);

  long saved_changes = app.changes;
  Input input;
  InputEcho echo(args.echo_input);
  ItemProbe probe(args.print_item);
  PanelDock dock;
  FrameRecorder recorder;
  OverwriteDialog overwrite;
  if (!args.record_dir.empty()) {
    app.panel.record_dir = args.record_dir;
    recorder.start(args.record_dir, app.run(), app.camera);  // IoError: exit 2 before the loop
    app.panel.recording = true;
  }
  FrameStats stats;
  SimClock clock(dt), props_clock(dt);
  scene::Scene scene;
  scene::SceneOptions scene_options;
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
    // The run's step may change (Open, a [sim] edit): the clocks and the
    // --exit-after count follow the run in force.
    const double run_dt = app.run().spec().sim.dt;
    if (clock.dt() != run_dt) {
      clock.set_dt(run_dt);
      props_clock.set_dt(run_dt);
    }
    const long exit_steps = args.exit_after > 0 ? std::lround(args.exit_after / run_dt) : -1;
    advance_sim(app, clock, props_clock, wall_dt, exit_steps);
    const bool finished = exit_steps >= 0 && app.run().step_count() >= exit_steps;

    const View before = view;
    view = current_view(window, app.panel_visible);
    if (!app.view_moved && !app.follow && (view.width != before.width || view.height != before.height)) {
      app.fit_camera(view.width, view.height, view.panel_px);  // a resize reframes an untouched view
    }
    app.camera.width = view.width;
    app.camera.height = view.height;
    if (app.follow) app.track_robot(view.panel_px);
    const std::optional<WorldSnapshot> snapshot = app.world().snapshot();
    const std::optional<Pose2> object = app.world().object_pose();
    scene_options.panel_robot = app.panel_visible && app.run().num_robots() > 1 ? app.panel.robot : -1;
    scene::build_run_scene(app.run(), app.histories(), snapshot ? &*snapshot : nullptr, object ? &*object : nullptr,
                           app.camera, scene_options, scene);
    renderer.draw(scene, app.camera);

    gui.new_frame();
    if (app.panel_visible) {
      const ImGuiIO& io = ImGui::GetIO();
      dock.update(io.DisplaySize.x, io.DisplaySize.y, panel_width(static_cast<int>(io.DisplaySize.x)));
      ui::validate_drafts(app.run(), app.panel);
      app.panel.progress = progress_text(app.monitor().robot(app.panel.robot).summary());
      app.panel.item_rects = probe.rects();
      const ui::PanelRequests requests =
          ui::draw_panel(app.run(), app.panel, panel_width(static_cast<int>(io.DisplaySize.x)), io.DisplaySize.y);
      draw_target_hint(app, view);
      app.panel.item_rects = nullptr;
      probe.after_panel();
      apply_requests(requests, app, recorder, overwrite);
    }
    draw_overwrite_dialog(app, overwrite);
    draw_help_overlay(input.help_visible(), view, app.single_robot() ? Scope::OneRobot : Scope::Coop);
    gui.render();

    take_pictures(app, recorder, view.width, view.height, pixels);
    if (finished) app.quit = true;
    if (app.quit && !args.screenshot_path.empty()) {
      try {
        save_framebuffer(args.screenshot_path, view.width, view.height, pixels);
      } catch (const std::exception& e) {
        exit_error = e.what();  // reported after the trace is safe
      }
    }
    window.swap();
    // Kept safe before the status says it was applied: a kill after that
    // line loses nothing. A drag is kept when the button comes up.
    if (app.changes != saved_changes && (SDL_GetMouseState(nullptr, nullptr) & SDL_BUTTON_LMASK) == 0) {
      session.save(text_in_force(app.run()));
      saved_changes = app.changes;
    }
    echo.status(app.panel.status);
    echo.readout(app.panel.readout);
    echo.flush();

    const Clock::time_point now = Clock::now();
    wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;
    stats.add(wall_dt);
    // Smoothed over about ten frames, so the panel's figure can be read.
    app.panel.frame_ms += 0.1 * (1e3 * wall_dt - app.panel.frame_ms);
    if (app.quit) break;
  }
  app.commit_trace();
  session.remove();  // a clean exit: nothing to restore
  if (recorder.active()) {
    try {
      recorder.stop();  // writes frames.json for what was recorded
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mmsim: recording: %s\n", e.what());
    }
  }
  stats.print(stderr);
  const bool dumped = dump_params_on_exit(args.dump_params_path, app.run());
  if (!exit_error.empty()) {
    std::fprintf(stderr, "mmsim: error: --screenshot-on-exit %s: %s\n", args.screenshot_path.c_str(),
                 exit_error.c_str());
    return 2;
  }
  return dumped ? 0 : 2;
}

}  // namespace mm::app

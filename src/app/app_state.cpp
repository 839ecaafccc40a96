#include "app/app_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/scenario_file.hpp"
#include "core/io/scenario_loader.hpp"
#include "scene/run_scene.hpp"

namespace mm::app {

AppState::AppState(const RunSpec& spec, const std::string& scenario_path) : file_spec_(spec) {
  start_run(spec);
  panel.scenario_path = scenario_path.empty() ? spec.source : scenario_path;
  panel.scenario_names = scenario_names();  // the picker's list
  start_histories();
  ui::sync_drafts(run(), panel);
  ui::record_plots(run(), panel);
}

void AppState::start_run(const RunSpec& spec) {
  stepper_.reset();  // it points to the world
  world_ = std::make_unique<RunWorld>(spec);
  stepper_ = std::make_unique<Stepper>(spec, world_.get());
}

void AppState::start_histories() {
  histories_.clear();
  for (int i = 0; i < run().num_robots(); ++i) {
    histories_.emplace_back(run().spec().sim.dt);
    histories_.back().record(run().robot(i));
  }
}

void AppState::open_trace(const std::string& path) {
  trace_file_ = std::make_unique<AtomicFile>(path);
  trace_ = std::make_unique<TraceWriter>(trace_file_->stream(), run().spec());
  trace_->write_header();
  trace_->write_row(run());
}

void AppState::commit_trace() {
  if (!trace_file_) return;
  trace_.reset();
  trace_file_->commit();
  trace_file_.reset();
}

void AppState::step() {
  if (halted) return;
  stepper_->step();
  Run& run = stepper_->run();
  if (!run.finite()) {
    // Never expected (the controller's laws are bounded); stop rather than
    // draw or trace garbage.
    halted = true;
    panel.paused = true;
    panel.status = "internal error: the state became non-finite; press R to reset";
    std::cerr << "mmsim: internal error: the state became non-finite at t = " << run.time() << " s\n";
    return;
  }
  const SimParams& clock = run.spec().sim;
  if (!end_reached_ && run.time() >= clock.duration - 0.5 * clock.dt) {
    end_reached_ = true;
    if (pause_at_end) {
      panel.paused = true;
      char text[96];
      std::snprintf(text, sizeof text, "T = %.4g s reached: paused; Space runs on", clock.duration);
      panel.status = text;
    }
  }
  for (int i = 0; i < run.num_robots(); ++i) histories_[static_cast<std::size_t>(i)].record(run.robot(i));
  if (++steps_since_plot_ >= kPlotEvery) {
    steps_since_plot_ = 0;
    ui::record_plots(run, panel);
  }
  if (trace_) trace_->write_row(run);
}

void AppState::reset() {
  stepper_->reset();  // the world with it
  start_histories();
  ui::clear_plots(panel);
  ui::record_plots(run(), panel);
  steps_since_plot_ = 0;
  halted = false;
  end_reached_ = false;
  ui::sync_drafts(run(), panel);
  if (trace_) trace_->write_row(run());  // the trace restarts at t = 0
}

void AppState::restart_with(const SimParams& sim) {
  RunSpec spec = spec_in_force(run());
  spec.sim = sim;
  start_run(spec);
  reset();
  ++changes;
}

void AppState::replace(const RunSpec& spec) {
  file_spec_ = spec;
  start_run(spec);
  panel.plots.clear();
  panel.robot = 0;
  edits.clear();
  reset();
  ++changes;
}

void AppState::set_target(const Vec2& target) {
  if (!single_robot() || !std::isfinite(target.x()) || !std::isfinite(target.y())) return;
  run().robot(0).set_target(target);
  panel.draft_target = target;
  ++changes;
}

void AppState::set_speed(double speed) { panel.speed = std::clamp(speed, kMinSpeed, kMaxSpeed); }

void AppState::fit_camera(int width, int height, double panel_px) {
  const int free_w = std::max(64, width - static_cast<int>(std::lround(panel_px)));
  camera = scene::fit_run_camera(run(), free_w, height, &focus_px_);
  focus_for_ = {width, height, panel_px};
  // Same picture over the full width: shift the centre right by half the
  // covered band so the content stays in the uncovered part.
  camera.center.x() += 0.5 * (width - free_w) / camera.pixels_per_meter;
  camera.width = width;
  camera.height = height;
  view_moved = false;
}

void AppState::track_robot(double panel_px) {
  const std::optional<Pose2> object = world_->object_pose();
  const Vec2 centre = object ? object->p : run().robot(0).kinematics().p_m;
  // Where a fit of this view would put the content's centre: clear of the
  // panel and the overlay (scene/camera_fit.hpp). Found again after a resize.
  const FocusFor now{camera.width, camera.height, panel_px};
  if (!(now == focus_for_)) {
    const int free_w = std::max(64, camera.width - static_cast<int>(std::lround(panel_px)));
    scene::fit_run_camera(run(), free_w, camera.height, &focus_px_);
    focus_for_ = now;
  }
  const double ppm = camera.pixels_per_meter;
  camera.center =
      centre - Vec2((focus_px_.x() - 0.5 * camera.width) / ppm, -(focus_px_.y() - 0.5 * camera.height) / ppm);
}

}  // namespace mm::app

#include "app/app_state.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene/camera_fit.hpp"

namespace mm::app {

AppState::AppState(const Scenario& scenario, const std::string& scenario_path)
    : run(scenario), sim(run.robot(0)), world(scenario), push(PushTask::from(scenario)), history(scenario.sim.dt) {
  panel.scenario_path = scenario_path.empty() ? scenario.source : scenario_path;
  ui::sync_drafts(sim, panel);
  history.record(sim);
  ui::record_plots(sim, panel);
}

void AppState::open_trace(const std::string& path) {
  trace_file_ = std::make_unique<AtomicFile>(path);
  trace_.emplace(trace_file_->stream(), run.spec());
  trace_->write_header();
  trace_->write_row(run);
}

void AppState::commit_trace() {
  if (!trace_file_) return;
  trace_.reset();
  trace_file_->commit();
  trace_file_.reset();
}

void AppState::step() {
  if (halted) return;
  run.step();
  if (!sim.finite()) {
    // Never expected (the controller's laws are bounded); stop rather than
    // draw or trace garbage.
    halted = true;
    panel.paused = true;
    panel.status = "internal error: the state became non-finite; press R to reset";
    std::cerr << "mmsim: internal error: the state became non-finite at t = " << sim.time() << " s\n";
    return;
  }
  world.advance(sim);
  if (push) push->update(sim, world);
  history.record(sim);
  if (++steps_since_plot_ >= kPlotEvery) {
    steps_since_plot_ = 0;
    ui::record_plots(sim, panel);
  }
  if (trace_) trace_->write_row(run);
}

void AppState::reset() {
  run.reset();
  world.reset(sim);
  // A new scenario (Open) may have another [push], or none.
  push = PushTask::from(sim.scenario());
  history.clear();
  history.record(sim);
  panel.plots.clear();
  ui::record_plots(sim, panel);
  steps_since_plot_ = 0;
  halted = false;
  ui::sync_drafts(sim, panel);
  if (trace_) trace_->write_row(run);  // the trace restarts at t = 0
}

void AppState::set_target(const Vec2& target) {
  if (!std::isfinite(target.x()) || !std::isfinite(target.y())) return;
  sim.set_target(target);
  panel.draft_target = target;
}

void AppState::set_speed(double speed) { panel.speed = std::clamp(speed, kMinSpeed, kMaxSpeed); }

void AppState::fit_camera(int width, int height, double panel_px) {
  const int free_w = std::max(64, width - static_cast<int>(std::lround(panel_px)));
  camera = scene::fit_camera(sim, free_w, height);
  // Same picture over the full width: shift the centre right by half the
  // covered band so the content stays in the uncovered part.
  camera.center.x() += 0.5 * (width - free_w) / camera.pixels_per_meter;
  camera.width = width;
  camera.height = height;
  view_moved = false;
}

void AppState::track_robot(double panel_px) {
  camera.center = sim.kinematics().p_m + Vec2(0.5 * panel_px / camera.pixels_per_meter, 0.0);
}

}  // namespace mm::app

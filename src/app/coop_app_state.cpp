#include "app/coop_app_state.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "app/app_state.hpp"  // kMinSpeed, kMaxSpeed
#include "scene/coop_scene.hpp"

namespace mm::app {

CoopAppState::CoopAppState(const RunSpec& scenario) : sim(scenario), world(sim.spec()) {
  histories.reserve(static_cast<std::size_t>(sim.num_robots()));
  for (int i = 0; i < sim.num_robots(); ++i) histories.emplace_back(sim.spec().sim.dt);
  record_histories();
}

void CoopAppState::record_histories() {
  for (int i = 0; i < sim.num_robots(); ++i) histories[static_cast<std::size_t>(i)].record(sim.robot(i));
}

void CoopAppState::open_trace(const std::string& path) {
  trace_file_ = std::make_unique<AtomicFile>(path);
  trace_.emplace(trace_file_->stream(), sim.spec());
  trace_->write_header();
  trace_->write_row(sim);
}

void CoopAppState::commit_trace() {
  if (!trace_file_) return;
  trace_.reset();
  trace_file_->commit();
  trace_file_.reset();
}

void CoopAppState::step() {
  if (halted) return;
  sim.step();
  if (!sim.finite()) {
    // Never expected (each controller's laws are bounded); stop rather than
    // draw or trace garbage.
    halted = true;
    panel.paused = true;
    panel.status = "internal error: the state became non-finite; press R to reset";
    std::cerr << "mmsim: internal error: the state became non-finite at t = " << sim.time() << " s\n";
    return;
  }
  world.advance(sim);
  record_histories();
  if (trace_) trace_->write_row(sim);
}

void CoopAppState::reset() {
  sim.reset();
  world.reset(sim);
  for (scene::History& h : histories) h.clear();
  record_histories();
  halted = false;
  if (trace_) trace_->write_row(sim);  // the trace restarts at t = 0
}

void CoopAppState::set_speed(double speed) { panel.speed = std::clamp(speed, kMinSpeed, kMaxSpeed); }

Pose2 CoopAppState::object_pose() const {
  const BodyPose body = world.object_pose();
  return Pose2{body.position, body.angle};
}

void CoopAppState::fit_camera(int width, int height, double panel_px) {
  const int free_w = std::max(64, width - static_cast<int>(std::lround(panel_px)));
  camera = scene::fit_coop_camera(sim, free_w, height);
  // Same picture over the full width, the content in the uncovered part
  // (as AppState::fit_camera).
  camera.center.x() += 0.5 * (width - free_w) / camera.pixels_per_meter;
  camera.width = width;
  camera.height = height;
  view_moved = false;
}

void CoopAppState::track_robot(double panel_px) {
  camera.center = object_pose().p + Vec2(0.5 * panel_px / camera.pixels_per_meter, 0.0);
}

}  // namespace mm::app

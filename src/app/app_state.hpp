// Everything one run of the window holds apart from SDL and GL: the run
// (one robot, or robots carrying an object), its Box2D world, one EE trail
// per robot, the panel's model, the camera and the optional trace. step()
// is the one place a sim step happens, so the world, trails, plots and
// trace never miss one.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/edit_history.hpp"
#include "core/sim/run.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/atomic_file.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "ui/panel.hpp"
#include "core/sim/stepper.hpp"
#include "world/run_world.hpp"

namespace mm::app {

// Speed limits and the factor of one +/- press [sim s per wall s].
inline constexpr double kMinSpeed = 0.1, kMaxSpeed = 10.0, kSpeedStep = 1.25;
// Panel samples are taken every this many steps (10 ms at dt = 1 ms).
inline constexpr long kPlotEvery = 10;

class AppState {
 public:
  AppState(const RunSpec& spec, const std::string& scenario_path);

  Run& run() { return stepper_->run(); }
  const Run& run() const { return stepper_->run(); }
  RunWorld& world() { return *world_; }
  const RunWorld& world() const { return *world_; }
  // The run monitor (the panel's cycles and progress, live).
  const RunMonitor& monitor() const { return stepper_->monitor(); }
  const std::vector<scene::History>& histories() const { return histories_; }
  // The robot a single-robot run has; a transport has no draggable target.
  bool single_robot() const { return run().transport() == nullptr; }

  ui::PanelModel panel;
  EditHistory edits;  // applied parameter edits, for undo and redo
  scene::Camera camera;
  bool follow = false;      // the camera tracks p_m (one robot) or the object
  bool view_moved = false;  // panned or zoomed by the user: a resize keeps the camera
  bool panel_visible = true;
  bool quit = false;
  bool step_requested = false;        // the panel's Step, taken this frame (N steps at once, input.cpp)
  bool screenshot_requested = false;  // F12, taken after the next frame is drawn
  bool halted = false;                // the state went non-finite: no more steps until reset
  // Pause once when t reaches the run's duration T (a note says so; Space
  // runs on). Off for --exit-after, whose S seconds a script asked for.
  bool pause_at_end = true;
  // Counts the changes to what is in force (an applied edit, undo, a target
  // move, an Open): the window keeps a copy safe when it moves on
  // (app/session_file.hpp).
  long changes = 0;
  // The target has been dragged in this window: the first-start hint
  // ("drag the red target") is gone for good.
  bool target_dragged = false;

  // Writes every step to path (and the current state now); commit_trace()
  // renames it into place. Throws IoError.
  void open_trace(const std::string& path);
  void commit_trace();
  bool tracing() const { return trace_ != nullptr; }

  // One step of every robot with everything that follows it.
  void step();
  void reset();
  // Starts over on another run (the window's Open), at its t = 0.
  void replace(const RunSpec& spec);
  // Starts over at t = 0 on the run in force (every robot's parameters as
  // edited) with another clock; the file, the chosen robot and the edit
  // history stay.
  void restart_with(const SimParams& sim);
  // The run as its file gave it (Open, or the command line): what "reset
  // to file" puts back.
  const RunSpec& file_spec() const { return file_spec_; }
  // Moves the set-point of a single robot (a drag or double-click), keeping
  // the panel's draft in step.
  void set_target(const Vec2& target);
  void set_speed(double speed);

  // Frames the run in a viewport of width x height drawable pixels whose
  // right panel_px are covered by the panel.
  void fit_camera(int width, int height, double panel_px);
  // follow: puts p_m, or the object, in the middle of the uncovered part.
  void track_robot(double panel_px);

 private:
  void start_histories();
  RunSpec file_spec_;
  // The world before the stepper, which points to it (core/sim/stepper.hpp).
  std::unique_ptr<RunWorld> world_;
  std::unique_ptr<Stepper> stepper_;
  void start_run(const RunSpec& spec);
  std::vector<scene::History> histories_;  // one per robot
  long steps_since_plot_ = 0;
  // The pixel where fit_camera put the content's centre, and the view it
  // was found for; follow keeps the robot there.
  struct FocusFor {
    int width = 0, height = 0;
    double panel_px = 0.0;
    bool operator==(const FocusFor&) const = default;
  };
  Vec2 focus_px_ = Vec2::Zero();
  FocusFor focus_for_;
  bool end_reached_ = false;  // t has reached T since the last reset
  std::unique_ptr<AtomicFile> trace_file_;
  std::unique_ptr<TraceWriter> trace_;
};

}  // namespace mm::app

// Everything one cooperative run of the window holds apart from SDL and GL:
// the Run, its Box2D world (the object hangs on the EEs), one EE
// trail per robot, the panel's model, the camera and the optional trace (the
// columns of mmsim-headless run on the same file). Its view flags and
// step()/reset() mirror AppState's, so the window's input handling serves both.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/run.hpp"
#include "core/sim/trace_writer.hpp"
#include "core/util/atomic_file.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "ui/coop_panel.hpp"
#include "world/coop_world.hpp"

namespace mm::app {

class CoopAppState {
 public:
  explicit CoopAppState(const RunSpec& scenario);

  Run sim;
  CoopWorld world;
  std::vector<scene::History> histories;  // one per robot
  ui::CoopPanelModel panel;
  scene::Camera camera;
  bool follow = false;         // the camera tracks the object
  bool view_moved = false;     // panned or zoomed by the user: a resize keeps the camera
  bool panel_visible = true;
  bool quit = false;
  bool step_requested = false; // the panel's Step, taken this frame (N steps at once, input.cpp)
  bool screenshot_requested = false;  // F12, taken after the next frame is drawn
  bool halted = false;         // the state went non-finite: no more steps until reset

  // Writes every step to path (and the current state now); commit_trace()
  // renames it into place. Throws IoError.
  void open_trace(const std::string& path);
  void commit_trace();

  // One step of every robot, with the world, trails and trace after it.
  void step();
  void reset();
  void set_speed(double speed);
  // The object as the Box2D world holds it.
  Pose2 object_pose() const;

  // Frames the robots along the object's path in a viewport of width x
  // height drawable pixels whose right panel_px are covered by the panel.
  void fit_camera(int width, int height, double panel_px);
  // follow: puts the object in the middle of the uncovered part.
  void track_robot(double panel_px);

 private:
  void record_histories();
  std::unique_ptr<AtomicFile> trace_file_;
  std::optional<TraceWriter> trace_;
};

}  // namespace mm::app

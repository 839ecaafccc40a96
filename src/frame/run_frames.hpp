// A run drawn frame by frame, as `render` draws it: stepped with its Box2D
// world (core/sim/stepper.hpp), each robot's history recorded at every step
// (trail and ghosts), and each frame's scene built with the camera fitted at
// t = 0 (frame_camera). render's frames and videos and the Python module's
// animate() come from it.
#pragma once

#include <functional>
#include <vector>

#include "core/sim/stepper.hpp"
#include "render/gl_renderer.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "scene/scene.hpp"
#include "scene/scene_builder.hpp"
#include "world/run_world.hpp"

namespace mm::frame {

class RunFrames {
 public:
  // width x height [px]; panel: the scene framed beside the panel, and a
  // cooperative run's robot 0 marked as the one it shows.
  RunFrames(const RunSpec& spec, int width, int height, bool panel);
  RunFrames(const RunFrames&) = delete;
  RunFrames& operator=(const RunFrames&) = delete;

  Run& run() { return stepper_.run(); }
  const scene::Camera& camera() const { return camera_; }

  // Steps until the run has made `step` steps; after each, on_step (may be
  // empty) sees the run. False when the state has become non-finite.
  bool advance_to(long step, const std::function<void(const Run&)>& on_step = {});
  // The run now, drawn by renderer into its viewport (the frame's size).
  void draw(render::Renderer& renderer);

 private:
  RunWorld world_;
  Stepper stepper_;
  std::vector<scene::History> histories_;
  scene::Camera camera_;
  scene::SceneOptions options_;
  scene::Scene scene_;  // rebuilt every frame, its capacity kept
};

}  // namespace mm::frame

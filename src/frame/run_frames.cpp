#include "frame/run_frames.hpp"

#include <optional>

#include "frame/panel_hook.hpp"
#include "scene/run_scene.hpp"

namespace mm::frame {

RunFrames::RunFrames(const RunSpec& spec, int width, int height, bool panel)
    : world_(spec), stepper_(spec, &world_), camera_(frame_camera(stepper_.run(), width, height, panel)) {
  const Run& r = stepper_.run();
  for (int i = 0; i < r.num_robots(); ++i) {
    histories_.emplace_back(spec.sim.dt);
    histories_.back().record(r.robot(i));
  }
  // The offline panel shows robot 0's sections (ui/panel.hpp): marked so.
  if (panel && r.num_robots() > 1) options_.panel_robot = 0;
}

bool RunFrames::advance_to(long step, const std::function<void(const Run&)>& on_step) {
  Run& r = stepper_.run();
  while (r.step_count() < step) {
    stepper_.step();
    for (int i = 0; i < r.num_robots(); ++i) histories_[static_cast<std::size_t>(i)].record(r.robot(i));
    if (on_step) on_step(r);
  }
  return r.finite();
}

void RunFrames::draw(render::Renderer& renderer) {
  const std::optional<WorldSnapshot> snapshot = world_.snapshot();
  const std::optional<Pose2> object = world_.object_pose();
  scene::build_run_scene(stepper_.run(), histories_, snapshot ? &*snapshot : nullptr, object ? &*object : nullptr,
                         camera_, options_, scene_);
  renderer.draw(scene_, camera_);
}

}  // namespace mm::frame

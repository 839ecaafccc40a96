#include "scene/run_scene.hpp"

#include "scene/camera_fit.hpp"
#include "scene/coop_scene.hpp"

namespace mm::scene {

void build_run_scene(const Run& run, const std::vector<History>& histories, const WorldSnapshot* world,
                     const Pose2* object, const Camera& cam, const SceneOptions& opt, Scene& out) {
  if (run.transport()) {
    build_coop_scene(run, histories, object, cam, out, opt.panel_robot);
  } else {
    build_scene(run.robot(0), histories.front(), world, cam, opt, out, &run.spec().world);
  }
}

Camera fit_run_camera(const Run& run, int width, int height, Vec2* focus_px) {
  return run.transport() ? fit_coop_camera(run, width, height, focus_px)
                         : fit_camera(run.robot(0), width, height, &run.spec().world, focus_px);
}

}  // namespace mm::scene

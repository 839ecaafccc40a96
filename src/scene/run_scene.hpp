// A run -> draw list, whatever its robots: one robot's scene
// (scene_builder.hpp) with its world, or a transport's (coop_scene.hpp)
// with the object. The one entry point front ends call.
#pragma once

#include <vector>

#include "core/sim/run.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "scene/scene.hpp"
#include "scene/scene_builder.hpp"
#include "core/spec/world_snapshot.hpp"

namespace mm::scene {

// histories: one per robot. world: one robot's Box2D snapshot, or null;
// object: a transport's object pose as the world holds it, or null for the
// EE-fitted one.
void build_run_scene(const Run& run, const std::vector<History>& histories, const WorldSnapshot* world,
                     const Pose2* object, const Camera& cam, const SceneOptions& opt, Scene& out);

// The camera that frames the run (camera_fit.hpp, fit_coop_camera).
// focus_px: where the framed content's centre lands [px] (null: not needed).
Camera fit_run_camera(const Run& run, int width, int height, Vec2* focus_px = nullptr);

}  // namespace mm::scene

// Cooperative run -> draw list: the object's reference path, the object at
// its actual pose (from the Box2D world when there is one) and, faint, at
// its reference pose; each robot coloured by its own mode, with its joints,
// its grasp target and its EE trail; an overlay with the shared path
// parameter and every robot's mode, and the mode legend.
#pragma once

#include <vector>

#include "core/sim/run.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

// histories: one per robot (recorded from sim.robot(i)), may be empty.
// object: the object pose to draw, null for the EE-fitted one.
// panel_robot: the robot the panel shows (framed and labelled), -1: none.
void build_coop_scene(const Run& sim, const std::vector<History>& histories, const Pose2* object, const Camera& cam,
                      Scene& out, int panel_robot = -1);

// Frames the robots at t = 0 carried rigidly with the object to every pose
// of its path (where they will roughly be as they carry it).
Camera fit_coop_camera(const Run& sim, int width, int height, Vec2* focus_px = nullptr);

}  // namespace mm::scene

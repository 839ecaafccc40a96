// Sim (+ history, + optional Box2D snapshot) -> draw list. The scene is
// rebuilt every frame into the same Scene, which keeps its capacity: after
// the first frames a build allocates nothing.
#pragma once

#include "core/sim/simulation.hpp"
#include "scene/camera.hpp"
#include "scene/history.hpp"
#include "scene/scene.hpp"
#include "core/spec/world_snapshot.hpp"

namespace mm::scene {

struct SceneOptions {
  bool grid = true;       // metric grid
  bool scale_bar = true;  // bottom-left
  bool world = true;      // walls and props, when a snapshot is given
  bool path = true;       // circle or polyline reference
  bool target = true;     // crosshair at the reference point
  bool trail = true;      // EE trail
  bool ghosts = true;     // the poses of the last whole seconds
  bool ranges = true;     // joint limit arcs, needles, prismatic strokes
  bool ellipse = true;    // manipulability ellipse
  bool overlay = true;    // state text, top-left
  bool legend = true;     // mode colours, under the overlay
  // Several robots: the one (0-based) whose sections the panel shows, framed
  // and labelled "(panel)"; -1 when no panel is drawn.
  int panel_robot = -1;
  // Drawn semi-axis [m] per unit singular value of J: the ellipse is the EE
  // velocity set for ||u_q|| <= 1, drawn as the displacement over this many
  // seconds. 0.2 puts the paper robot's sigma_max (about 1.5 m/rad) at 0.3 m,
  // under half a link, and sigma_min at the rho' = 4 switch at 0.05 m.
  double ellipse_scale = 0.2;
  double grid_min_px = 40.0;  // minor grid lines at least this far apart [px]
};

// Fills out (everything but out.clear is replaced). Links take the colour
// of the current mode (palette.hpp; t has its own colour). world: the Box2D
// world's bodies now (null: none); surroundings: the robot's props and push
// task as the file gives them, for the push goal (null: none).
void build_scene(const Simulation& sim, const History& hist, const WorldSnapshot* world, const Camera& cam,
                 const SceneOptions& opt, Scene& out, const WorldSpec* surroundings = nullptr);

}  // namespace mm::scene

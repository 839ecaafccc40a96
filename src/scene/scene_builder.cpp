#include "scene/scene_builder.hpp"

#include "scene/grid.hpp"
#include "scene/label_writer.hpp"
#include "scene/markers.hpp"
#include "scene/overlay.hpp"
#include "scene/palette.hpp"
#include "scene/robot_shapes.hpp"
#include "scene/world_shapes.hpp"

namespace mm::scene {

void build_scene(const Simulation& sim, const History& hist, const WorldSnapshot* world, const Camera& cam,
                 const SceneOptions& opt, Scene& out, const WorldSpec* surroundings) {
  out.clear_shapes();  // labels are not cleared: LabelWriter reuses their strings
  LabelWriter labels(out);

  const RobotSpec& sc = sim.robot_spec();
  const Robot& robot = sc.robot;
  const BodySpec& body = sc.body;
  const Kinematics& k = sim.kinematics();

  if (opt.grid) add_grid(cam, opt.grid_min_px, out);
  if (world && opt.world) add_world(*world, out);
  if (opt.path) add_path(sim.path(), out);
  if (opt.path && surroundings) add_push_goal(surroundings->push, out);
  if (opt.trail) add_trail(hist.trail(), k.p_e, sim.time(), hist.options().trail_seconds, out);
  if (opt.ghosts) {
    Kinematics gk;
    for (std::size_t i = 0; i < hist.ghosts().size(); ++i) {
      compute_kinematics(robot, hist.ghosts()[i].state, gk);
      add_ghost(robot, body, gk, out);
    }
  }

  RobotHits hits;
  if (world && opt.world) {
    hits.chassis = world->chassis_hit;
    hits.ee = world->ee_hit;
    hits.links = &world->link_hit;
  }
  add_robot(robot, body, k, mode_color(sim.mode().mode), hits, out);
  add_joints(robot, body, k, sim.state().q, sc.controller.eps_e_switch, opt.ranges, hits, out);
  if (opt.ellipse) add_manipulability(k, opt.ellipse_scale, out);
  if (opt.target) add_target(sim.reference().p, out);

  float y = 0.0f;
  const bool compact = cam.height < kCompactOverlayHeight;
  if (opt.overlay) y = add_overlay(sim, world, out, labels, compact);
  if (opt.legend && !compact) add_legend(sim.mode().mode, y, out, labels);
  if (opt.scale_bar) add_scale_bar(cam, out, labels);
  labels.finish();
}

}  // namespace mm::scene

// What each marking of the scene means: the one table F1 shows
// (app/help_overlay.cpp) beside the keys, so that a new user can tell the
// crosshair from the ellipse. The words follow what scene_builder.cpp,
// markers.cpp, robot_shapes.cpp, overlay.cpp and history.hpp draw.
#pragma once

namespace mm::scene {

struct Marking {
  const char* mark;     // as a user sees it
  const char* meaning;  // what it shows, and what to do with it
};

inline constexpr Marking kSceneMarkings[] = {
    {"red crosshair", "the reference: the target (drag it, or double-click), or a path's point"},
    {"faint red line", "a path scenario's reference path"},
    {"link colour", "the mode: e blue, m orange, p green, t pink (the legend)"},
    {"blue ellipse at the EE", "manipulability (J J^T): it thins near a singularity, where ||J+|| grows"},
    {"arcs at the joints", "a joint's range [min, max] and a needle at q; red within eps_e' of a limit"},
    {"grey ghost poses", "the robot at the last three whole seconds of the run"},
    {"dark trail from the EE", "where the EE went over the last 20 s, fading with age"},
    {"align (overlay)", "<R e1, p_e - p_m>: m hands to p at |align| <= eps_m', p back at >= delta_p"},
    {"overlap (overlay)", "a robot body inside a wall: now or none, and the steps so far"},
    {"dark frame, \"(panel)\"", "with several robots: the one whose sections the panel shows and edits"},
};

}  // namespace mm::scene

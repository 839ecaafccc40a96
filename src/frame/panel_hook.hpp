// --panel: the Dear ImGui panel drawn over every frame, after the scene and
// before the pixels are read, into the same GL context and framebuffer; and
// the camera a render frames its run with. A library of their own
// (mm_frame), for render and the Python module's render().
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/camera.hpp"

namespace mm {
class Run;
}

namespace mm::frame {

// Draws the panel over a width x height [px] frame.
using PanelHook = std::function<void(int width, int height)>;

// The panel for a render of run, or an empty hook when no panel is built
// into this program (then --panel is refused before rendering).
// In its first frame, the panel prints "mmsim-headless: item KEY at X0 Y0
// X1 Y1" [px] (or "... not found in the panel") on stdout for each of
// print_items, as the window's --print-item does. sections: the names of
// the sections drawn (render --panel-sections, each in ui::kPanelSections),
// empty for the default.
PanelHook make_panel_hook(const Run& run, const std::vector<std::string>& print_items = {},
                          const std::vector<std::string>& sections = {});

// The camera of a whole render, fitted to run (at t = 0): with the panel,
// the scene is framed in the part of the picture that the panel leaves free.
scene::Camera frame_camera(const Run& run, int width, int height, bool panel);

}  // namespace mm::frame

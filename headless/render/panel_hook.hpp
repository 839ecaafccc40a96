// --panel: the Dear ImGui panel drawn over every frame, after the scene and
// before the pixels are read, into the same GL context and framebuffer.
#pragma once

#include <functional>

namespace mm {
class Run;
}

namespace mm::cli {

// Draws the panel over a width x height [px] frame.
using PanelHook = std::function<void(int width, int height)>;

// The panel for a render of run, or an empty hook when no panel is built
// into this program (then --panel is refused before rendering).
PanelHook make_panel_hook(const Run& run);

}  // namespace mm::cli

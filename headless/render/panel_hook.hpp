// --panel: the Dear ImGui panel drawn over every frame, after the scene and
// before the pixels are read, into the same GL context and framebuffer.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mm {
class Run;
}

namespace mm::cli {

// Draws the panel over a width x height [px] frame.
using PanelHook = std::function<void(int width, int height)>;

// The panel for a render of run, or an empty hook when no panel is built
// into this program (then --panel is refused before rendering).
// In its first frame, the panel prints "mmsim-headless: item KEY at X0 Y0
// X1 Y1" [px] (or "... not found in the panel") on stdout for each of
// print_items, as the window's --print-item does.
PanelHook make_panel_hook(const Run& run, const std::vector<std::string>& print_items = {});

}  // namespace mm::cli

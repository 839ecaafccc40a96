// The window's geometry as one frame sees it: drawable size in pixels, the
// pixels per window point, and the band on the right covered by the panel.
#pragma once

#include <algorithm>

#include "core/model/types.hpp"

namespace mm::app {

// The panel's width [window points]; narrower windows give it at most 45 %.
inline constexpr float kPanelWidth = 400.0f;

struct View {
  int width = 1280, height = 720;  // drawable [px]
  Vec2 scale = Vec2(1.0, 1.0);     // drawable px per window point
  double panel_px = 0.0;           // covered band on the right [drawable px], 0 when hidden

  // Window points (SDL mouse events) -> drawable pixels (the camera's units).
  Vec2 to_pixels(double x, double y) const { return {x * scale.x(), y * scale.y()}; }
};

// The panel width [window points] for a window that many points wide.
inline float panel_width(int window_width) { return std::min(kPanelWidth, 0.45f * static_cast<float>(window_width)); }

class Window;
// The window's view this frame (view.cpp).
View current_view(const Window& window, bool panel_visible);

}  // namespace mm::app

#include "app/view.hpp"

#include "app/window.hpp"

namespace mm::app {

View current_view(const Window& window, bool panel_visible) {
  View v;
  window.drawable_size(v.width, v.height);
  v.scale = window.pixel_scale();
  int ww = 0, wh = 0;
  window.window_size(ww, wh);
  v.panel_px = panel_visible ? panel_width(ww) * v.scale.x() : 0.0;
  return v;
}

}  // namespace mm::app

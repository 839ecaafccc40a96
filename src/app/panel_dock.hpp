// Keeps the panel docked to the right edge: Dear ImGui 1.86 has no docking,
// and the panel places itself only on first use, so a window resize would
// leave it stranded, and a layout remembered from another window size
// (imgui.ini) would put it anywhere. Call between NewFrame and draw_panel.
#pragma once

namespace mm::app {

// Name of the panel's ImGui window (ui/panel.cpp begins it as "mmsim").
inline constexpr const char* kPanelWindowName = "mmsim";

class PanelDock {
 public:
  // display_w, display_h: the window [points], this frame; dock_w: the
  // docked panel's width for it [points] (view.hpp, panel_width).
  // On the first frame the panel is docked, whatever the saved layout
  // says: a place saved in a window of another size is no place for this
  // one. On a resize a docked panel stays docked, at the new dock width
  // and full height; a panel the user floated stays where it is if it
  // still fits, and is docked again if it does not.
  void update(float display_w, float display_h, float dock_w);

 private:
  bool seen_ = false;
  float last_w_ = 0, last_h_ = 0;
};

}  // namespace mm::app

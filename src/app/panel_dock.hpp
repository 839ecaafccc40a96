// Keeps the panel docked to the right edge: Dear ImGui 1.86 has no docking,
// and the panel places itself only on first use, so a window resize would
// leave it stranded (or off-screen, with a layout remembered from a larger
// window). Call between NewFrame and draw_panel.
#pragma once

namespace mm::app {

// Name of the panel's ImGui window (ui/panel.cpp begins it as "mmsim").
inline constexpr const char* kPanelWindowName = "mmsim";

class PanelDock {
 public:
  // display_w, display_h: the window [points], this frame.
  void update(float display_w, float display_h);

 private:
  bool seen_ = false;
  float last_w_ = 0, last_h_ = 0;
};

}  // namespace mm::app

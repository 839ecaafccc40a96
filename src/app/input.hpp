// Mouse and keys -> actions on the app. Events that Dear ImGui wants (the
// pointer over the panel, a field being typed into) never reach the scene.
//
// Mouse: left-drag on the target crosshair moves the set-point live,
// double-click puts it under the cursor, left-drag on a prop pulls it with
// the world's mouse joint, left-drag elsewhere or right/middle-drag pans,
// the wheel zooms about the cursor.
// Keys: Space run/pause, N step, R reset, +/- speed, H panel, C centre,
// F follow, F12 screenshot, Esc/Q quit.
// A cooperative run has the same pan, zoom and keys; it has no target to
// drag and no props, so a left drag there always pans.
#pragma once

#include "app/app_state.hpp"
#include "app/imgui_layer.hpp"
#include "app/view.hpp"

union SDL_Event;

namespace mm::app {

// A press this close to the target's pixel grabs it [window points].
inline constexpr double kTargetPickRadius = 12.0;
// Zoom per wheel notch.
inline constexpr double kZoomStep = 1.15;
// Zoom limits of the wheel [px/m].
inline constexpr double kMinZoom = 5.0, kMaxZoom = 4000.0;

class Input {
 public:
  void handle(const SDL_Event& event, const ImGuiLayer& gui, const View& view, AppState& app);
  bool dragging() const { return drag_ != Drag::None; }

 private:
  enum class Drag { None, Target, Prop, Pan };
  void press(const SDL_Event& event, const ImGuiLayer& gui, const View& view, AppState& app);
  void motion(const SDL_Event& event, const View& view, AppState& app);
  void release(AppState& app);
  void key(const SDL_Event& event, const View& view, AppState& app);
  // A left press at px (world point world) with that many clicks: what it
  // grabs beyond a pan. One robot: the target or a prop; cooperative: nothing.
  static Drag grab(int clicks, const View& view, const Vec2& px, const Vec2& world, AppState& app);
  static void drag_grab(Drag drag, const Vec2& world, AppState& app);
  static void release_grab(Drag drag, AppState& app);

  Drag drag_ = Drag::None;
  unsigned button_ = 0;        // the button that started the drag
  Vec2 last_px_ = Vec2::Zero(); // last pointer position [drawable px]
};

}  // namespace mm::app

// Mouse and keys -> actions on the app. Events that Dear ImGui wants (the
// pointer over the panel, a field being typed into) never reach the scene.
//
// The keys and mouse actions are listed, with what each does, in one table
// (bindings.hpp); keys are dispatched through it, so F1's help and mmsim
// --help cannot drift from what happens here.
// Mouse: left-drag on the target crosshair moves the set-point live,
// double-click puts it under the cursor, left-drag on a prop pulls it with
// the world's mouse joint, left-drag elsewhere or right/middle-drag pans,
// the wheel zooms about the cursor; a .toml file dropped on the window is
// opened as the panel's Open does. The keys are the binding table's
// (app/bindings.hpp; F1 shows them).
// A cooperative run has the same pan, zoom and keys; it has no target to
// drag and no props, so a left drag there always pans.
#pragma once

#include <string>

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
  // F1 toggles the help overlay; the overlay's close button clears it.
  bool& help_visible() { return help_; }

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
  // A file dropped on the window (SDL_DROPFILE).
  static void drop(const std::string& path, AppState& app);

  Drag drag_ = Drag::None;
  unsigned button_ = 0;          // the button that started the drag
  Vec2 last_px_ = Vec2::Zero();  // last pointer position [drawable px]
  bool help_ = false;            // the F1 overlay is shown
};

}  // namespace mm::app

#include "app/input.hpp"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/bindings.hpp"
#include "app/panel_actions.hpp"

namespace mm::app {

void Input::handle(const SDL_Event& event, const ImGuiLayer& gui, const View& view, AppState& app) {
  switch (event.type) {
    case SDL_MOUSEBUTTONDOWN:
      if (drag_ == Drag::None) press(event, gui, view, app);
      break;
    case SDL_MOUSEMOTION:
      if (drag_ != Drag::None) motion(event, view, app);
      break;
    case SDL_MOUSEBUTTONUP:
      if (drag_ != Drag::None && event.button.button == button_) release(app);
      break;
    case SDL_MOUSEWHEEL: {
      if (gui.wants_mouse() || event.wheel.y == 0) break;
      int x = 0, y = 0;
      SDL_GetMouseState(&x, &y);
      if (gui.window_at(Vec2(x, y))) break;
      const double ppm = app.camera.pixels_per_meter;
      const double target = std::clamp(ppm * std::pow(kZoomStep, event.wheel.y), kMinZoom, kMaxZoom);
      app.camera.zoom_about(view.to_pixels(x, y), target / ppm);
      app.view_moved = true;
      break;
    }
    case SDL_KEYDOWN:
      if (!gui.wants_keyboard()) key(event, view, app);
      break;
    case SDL_DROPFILE:
      if (event.drop.file != nullptr) {
        const std::string path = event.drop.file;
        SDL_free(event.drop.file);  // SDL hands the string over to the handler
        drop(path, app);
      }
      break;
    case SDL_DROPTEXT:
      SDL_free(event.drop.file);  // dropped text is not a file: nothing to open
      break;
    default:
      break;
  }
}

void Input::press(const SDL_Event& event, const ImGuiLayer& gui, const View& view, AppState& app) {
  const SDL_MouseButtonEvent& b = event.button;
  if (gui.wants_mouse() || gui.window_at(Vec2(b.x, b.y))) return;
  const Vec2 px = view.to_pixels(b.x, b.y);
  const Vec2 world = app.camera.to_world(px);
  last_px_ = px;
  button_ = b.button;
  if (b.button == SDL_BUTTON_RIGHT || b.button == SDL_BUTTON_MIDDLE) {
    drag_ = Drag::Pan;
    return;
  }
  if (b.button != SDL_BUTTON_LEFT) return;
  drag_ = grab(b.clicks, view, px, world, app);
}

// A transport has no target to drag and no props: a left drag there pans.
Input::Drag Input::grab(int clicks, const View& view, const Vec2& px, const Vec2& world, AppState& app) {
  World* single = app.world().single();
  if (!app.single_robot() || single == nullptr) return Drag::Pan;
  if (clicks >= 2) {
    app.set_target(world);  // and keep dragging it while the button is held
    app.target_dragged = true;
    return Drag::Target;
  }
  const Vec2 target_px = app.camera.to_pixels(app.run().robot(0).reference().p);
  const double pick = kTargetPickRadius * std::max(view.scale.x(), view.scale.y());
  if ((target_px - px).norm() <= pick) {
    app.target_dragged = true;
    return Drag::Target;
  }
  if (const std::optional<int> prop = single->prop_at(world)) {
    single->grab(*prop, world);
    return Drag::Prop;
  }
  return Drag::Pan;
}

void Input::drop(const std::string& path, AppState& app) { open_dropped_file(app, path); }

void Input::drag_grab(Drag drag, const Vec2& world, AppState& app) {
  if (drag == Drag::Target) app.set_target(world);
  if (drag == Drag::Prop) app.world().single()->drag_to(world);
}

void Input::release_grab(Drag drag, AppState& app) {
  if (drag == Drag::Prop) app.world().single()->release();
}

void Input::motion(const SDL_Event& event, const View& view, AppState& app) {
  const Vec2 px = view.to_pixels(event.motion.x, event.motion.y);
  const Vec2 world = app.camera.to_world(px);
  switch (drag_) {
    case Drag::Target:
    case Drag::Prop:
      drag_grab(drag_, world, app);
      break;
    case Drag::Pan:
      app.camera.pan_pixels(px - last_px_);
      app.view_moved = true;
      app.follow = false;  // a pan means the user wants the camera where they put it
      break;
    case Drag::None:
      break;
  }
  last_px_ = px;
}

void Input::release(AppState& app) {
  release_grab(drag_, app);
  drag_ = Drag::None;
  button_ = 0;
}

void Input::key(const SDL_Event& event, const View& view, AppState& app) {
  const bool repeat = event.key.repeat != 0;
  const unsigned mods =
      ((event.key.keysym.mod & KMOD_CTRL) ? kCtrl : 0u) | ((event.key.keysym.mod & KMOD_SHIFT) ? kShift : 0u);
  switch (action_for_key(event.key.keysym.sym, mods)) {
    case KeyAction::RunPause:
      if (!repeat) app.panel.paused = !app.panel.paused;
      break;
    case KeyAction::Step:
      // Stepped here, in the order of the frame's events: at a low frame
      // rate two presses (or N, R, N) can arrive in one frame.
      app.panel.paused = true;
      app.step();
      break;
    case KeyAction::Reset:
      if (!repeat) app.reset();
      break;
    case KeyAction::Faster:
      app.set_speed(app.panel.speed * kSpeedStep);
      break;
    case KeyAction::Slower:
      app.set_speed(app.panel.speed / kSpeedStep);
      break;
    case KeyAction::TogglePanel:
      if (!repeat) app.panel_visible = !app.panel_visible;
      break;
    case KeyAction::Centre:
      if (!repeat) app.fit_camera(view.width, view.height, view.panel_px);
      break;
    case KeyAction::Follow:
      if (!repeat) app.follow = !app.follow;
      break;
    case KeyAction::Help:
      if (!repeat) help_ = !help_;
      break;
    case KeyAction::Screenshot:
      if (!repeat) app.screenshot_requested = true;
      break;
    case KeyAction::Quit:
      app.quit = true;
      break;
    case KeyAction::Undo:
      undo_edit(app);
      break;
    case KeyAction::Redo:
      redo_edit(app);
      break;
    case KeyAction::None:
      break;
  }
}

}  // namespace mm::app

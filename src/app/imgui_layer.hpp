// Dear ImGui on the window: the SDL2 platform backend, the OpenGL 3
// backend, and the layout file (ini_path.hpp). One per window.
#pragma once

#include <SDL.h>

#include <string>
#include <vector>

#include "app/window.hpp"

namespace mm::app {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(const Window& window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Call once per frame before polling events, then process() each one.
  // Dear ImGui 1.86 reads keys as up/down state at each new frame, so a key
  // pressed and released between two frames (a quick tap, or a slow frame)
  // would never be seen. So once a key went down in a frame's events, every
  // later release (its own, or a modifier's) is held back to the next frame.
  void begin_events();
  void process(const SDL_Event& event);
  void new_frame();
  void render();  // into the current framebuffer, over the scene

  // As of the last frame: ImGui owns the mouse or keyboard (a hovered or
  // dragged panel, a text field being edited).
  bool wants_mouse() const;
  bool wants_keyboard() const;
  // A visible ImGui window covers this point [window points]. Checked on a
  // press, so a click that lands before ImGui has seen the pointer move
  // there still goes to the panel, not to the scene under it.
  bool window_at(const Vec2& point) const;

  const std::string& ini_path() const { return ini_path_; }

 private:
  void forward(const SDL_Event& event);
  std::string ini_path_;         // io.IniFilename points into it
  bool key_went_down_ = false;   // since begin_events()
  std::vector<SDL_Event> held_;  // releases for the next frame
  // The pointer [window points] as the last motion event put it.
  float pointer_x_ = 0, pointer_y_ = 0;
  bool have_pointer_ = false;  // a motion event came since the pointer last left the window
};

}  // namespace mm::app

// The SDL2 window with an OpenGL 3.3 core context. HiDPI-aware: SDL reports
// mouse positions in window points while GL draws in drawable pixels; on a
// HiDPI screen the drawable is larger (pixel_scale() > 1).
#pragma once

#include <stdexcept>
#include <string>

#include "core/model/types.hpp"

struct SDL_Window;

namespace mm::app {

// No display, or no window or GL context on it: exit code 3.
class NoDisplay : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Window {
 public:
  // Throws NoDisplay. width, height in screen points.
  Window(const std::string& title, int width, int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  SDL_Window* sdl() const { return window_; }
  void* gl_context() const { return context_; }
  // Shows the frame (then waits MMSIM_TEST_FRAME_DELAY_MS, a test-only slow motion).
  void swap();

  // Current sizes: window in points (mouse events), drawable in pixels (GL).
  void window_size(int& w, int& h) const;
  void drawable_size(int& w, int& h) const;
  // Drawable pixels per window point, per axis.
  Vec2 pixel_scale() const;

 private:
  SDL_Window* window_ = nullptr;
  void* context_ = nullptr;
  int frame_delay_ms_ = 0;  // [ms]
};

}  // namespace mm::app

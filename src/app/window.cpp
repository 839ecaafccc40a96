#include "app/window.hpp"

#include <SDL.h>

#include <cstdlib>
#include <string>

#include "core/util/input_error.hpp"

namespace mm::app {

namespace {

// Left to itself SDL falls back on its "offscreen" driver when there is no
// display, and the window would run unseen; it also tries Wayland with no
// compositor, whose library then prints to stderr. So, unless the user
// chose a driver (SDL_VIDEODRIVER), only real displays are tried.
void choose_video_drivers() {
  if (std::getenv("SDL_VIDEODRIVER") != nullptr) return;
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  SDL_SetHint(SDL_HINT_VIDEODRIVER, wayland != nullptr && wayland[0] != '\0' ? "x11,wayland,KMSDRM" : "x11,KMSDRM");
}

// MMSIM_TEST_FRAME_DELAY_MS: a test-only wait after every frame [ms], to
// prove that the window takes every input at a low frame rate (the app.*
// tests run once more with it, see Makefile, test-app-slow).
int test_frame_delay_ms() {
  const char* text = std::getenv("MMSIM_TEST_FRAME_DELAY_MS");
  if (text == nullptr || text[0] == '\0') return 0;
  const std::string s(text);
  if (s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos || std::stoi(s) > 10000) {
    throw InputError("MMSIM_TEST_FRAME_DELAY_MS", "environment variable MMSIM_TEST_FRAME_DELAY_MS = '" + s +
                                                      "': must be a whole number of milliseconds in [0, 10000]");
  }
  return std::stoi(s);
}

}  // namespace

Window::Window(const std::string& title, int width, int height) : frame_delay_ms_(test_frame_delay_ms()) {
  choose_video_drivers();
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
    throw NoDisplay(std::string("no display available (SDL: ") + SDL_GetError() + ")");
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, SDL_GL_CONTEXT_FORWARD_COMPATIBLE_FLAG);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);  // 2D: no depth buffer
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 0);
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, flags);
  if (window_ == nullptr) {
    const std::string error = SDL_GetError();
    SDL_Quit();
    throw NoDisplay("no display available (SDL: " + error + ")");
  }
  context_ = SDL_GL_CreateContext(window_);
  if (context_ == nullptr) {
    const std::string error = SDL_GetError();
    SDL_DestroyWindow(window_);
    SDL_Quit();
    throw NoDisplay("no OpenGL 3.3 core context on this display (SDL: " + error + ")");
  }
  SDL_GL_MakeCurrent(window_, context_);
  // Vsync where the display has it; Xvfb has none and then frames run free.
  SDL_GL_SetSwapInterval(1);
}

Window::~Window() {
  if (context_ != nullptr) SDL_GL_DeleteContext(context_);
  if (window_ != nullptr) SDL_DestroyWindow(window_);
  SDL_Quit();
}

void Window::swap() {
  SDL_GL_SwapWindow(window_);
  if (frame_delay_ms_ > 0) SDL_Delay(static_cast<Uint32>(frame_delay_ms_));
}

void Window::window_size(int& w, int& h) const { SDL_GetWindowSize(window_, &w, &h); }

void Window::drawable_size(int& w, int& h) const { SDL_GL_GetDrawableSize(window_, &w, &h); }

Vec2 Window::pixel_scale() const {
  int ww = 0, wh = 0, dw = 0, dh = 0;
  window_size(ww, wh);
  drawable_size(dw, dh);
  if (ww <= 0 || wh <= 0) return Vec2(1.0, 1.0);
  return Vec2(static_cast<double>(dw) / ww, static_cast<double>(dh) / wh);
}

}  // namespace mm::app

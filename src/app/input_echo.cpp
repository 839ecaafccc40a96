#include "app/input_echo.hpp"

#include <cstdio>

namespace mm::app {

std::string describe_input(const SDL_Event& event) {
  switch (event.type) {
    case SDL_KEYDOWN: {
      std::string mods;
      const Uint16 m = event.key.keysym.mod;
      const SDL_Keycode k = event.key.keysym.sym;
      const bool is_modifier = k == SDLK_LCTRL || k == SDLK_RCTRL || k == SDLK_LSHIFT || k == SDLK_RSHIFT ||
                               k == SDLK_LALT || k == SDLK_RALT || k == SDLK_LGUI || k == SDLK_RGUI;
      if (!is_modifier) {
        if ((m & KMOD_CTRL) != 0) mods += "ctrl+";
        if ((m & KMOD_SHIFT) != 0) mods += "shift+";
        if ((m & KMOD_ALT) != 0) mods += "alt+";
      }
      return "key " + mods + SDL_GetKeyName(k) + (event.key.repeat != 0 ? " repeat" : "");
    }
    case SDL_TEXTINPUT:
      return std::string("text ") + event.text.text;
    case SDL_MOUSEWHEEL:
      return "wheel " + std::to_string(event.wheel.y);
    case SDL_MOUSEBUTTONDOWN:
      return "button " + std::to_string(event.button.button) + " down";
    case SDL_MOUSEBUTTONUP:
      return "button " + std::to_string(event.button.button) + " up";
    // The file's name is gone by now (the window frees it when it takes it).
    case SDL_DROPFILE:
      return "drop";
    case SDL_MOUSEMOTION:
      return "motion " + std::to_string(event.motion.x) + " " + std::to_string(event.motion.y);
    default:
      return {};
  }
}

void InputEcho::event(const SDL_Event& event) {
  if (!enabled_) return;
  const std::string line = describe_input(event);
  if (!line.empty()) pending_ += "mmsim: input " + line + "\n";
}

void InputEcho::status(const std::string& text) {
  if (!enabled_ || text == last_status_) return;
  last_status_ = text;
  if (!text.empty()) pending_ += "mmsim: status " + text + "\n";
}

void InputEcho::readout(const std::string& text) {
  if (!enabled_ || text == last_readout_) return;
  last_readout_ = text;
  if (text.empty()) return;
  std::string line = text;
  for (std::size_t at = line.find('\n'); at != std::string::npos; at = line.find('\n', at)) line.replace(at, 1, "; ");
  pending_ += "mmsim: readout " + line + "\n";
}

void InputEcho::flush() {
  if (!enabled_ || pending_.empty()) return;
  std::fputs(pending_.c_str(), stdout);
  std::fflush(stdout);
  pending_.clear();
}

}  // namespace mm::app

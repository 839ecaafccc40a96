#include "app/bindings.hpp"

#include <SDL_keycode.h>

namespace mm::app {

namespace {

const KeyBinding kKeys[] = {
    {KeyAction::RunPause, "Space", "run / pause", {SDLK_SPACE}},
    {KeyAction::Step, "N", "one step (pauses)", {SDLK_n}},
    {KeyAction::Reset, "R", "reset to t = 0", {SDLK_r}},
    // = is the + key without Shift on a US layout.
    {KeyAction::Faster, "+", "faster (x1.25, up to x10)", {SDLK_PLUS, SDLK_EQUALS, SDLK_KP_PLUS}},
    {KeyAction::Slower, "-", "slower (/1.25, down to x0.1)", {SDLK_MINUS, SDLK_KP_MINUS}},
    {KeyAction::TogglePanel, "H", "hide / show the panel", {SDLK_h}},
    {KeyAction::Centre, "C", "centre the view on the scene", {SDLK_c}},
    {KeyAction::Follow, "F", "follow the robot (the object in a cooperative scene)", {SDLK_f}},
    {KeyAction::Help, "F1", "show / hide the list of keys and mouse actions", {SDLK_F1}},
    {KeyAction::Screenshot, "F12", "screenshot (mmsim-screenshot-N.png)", {SDLK_F12}},
    {KeyAction::Quit, "Esc / Q", "quit", {SDLK_ESCAPE, SDLK_q}},
    {KeyAction::Undo, "Ctrl+Z", "undo the last applied parameter edit", {SDLK_z}, kCtrl},
    {KeyAction::Redo, "Ctrl+Shift+Z", "redo an undone edit", {SDLK_z}, kCtrl | kShift},
};

const MouseBinding kMouse[] = {
    {"left-drag the target", "move the target; the controller follows it live", Scope::OneRobot},
    {"double-click", "put the target there", Scope::OneRobot},
    {"left-drag a prop", "pull it (a mouse joint)", Scope::OneRobot},
    {"left-drag elsewhere", "pan", Scope::OneRobot},
    {"left-drag", "pan", Scope::Coop},
    {"right- or middle-drag", "pan", Scope::Both},
    {"wheel", "zoom about the cursor", Scope::Both},
    {"drop a .toml file", "open it (as the panel's Open)", Scope::OneRobot},
    {"drag a panel number", "scrub it; it applies when the button is released", Scope::Both},
    {"click a panel number", "type a value (Ctrl+click too); Enter applies it, Esc keeps the old", Scope::Both},
};

}  // namespace

std::span<const KeyBinding> key_bindings() { return kKeys; }
std::span<const MouseBinding> mouse_bindings() { return kMouse; }

KeyAction action_for_key(int sdl_keycode, unsigned mods) {
  if (sdl_keycode == 0) return KeyAction::None;
  for (const KeyBinding& b : kKeys) {
    const bool ctrl = (b.mods & kCtrl) != 0;
    if (ctrl != ((mods & kCtrl) != 0)) continue;
    if (ctrl && (b.mods & kShift) != (mods & kShift)) continue;
    for (const int code : b.codes) {
      if (code == sdl_keycode) return b.action;
    }
  }
  return KeyAction::None;
}

}  // namespace mm::app

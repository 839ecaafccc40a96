// Every key and mouse action of the window, in one table: Input dispatches
// keys through it (input.cpp), and the F1 help overlay (help_overlay.hpp)
// and mmsim --help (app_args.cpp) list it, so what is documented is what
// the window does.
#pragma once

#include <span>

namespace mm::app {

enum class KeyAction {
  None,
  RunPause,
  Step,
  Reset,
  Faster,
  Slower,
  TogglePanel,
  Centre,
  Follow,
  Help,
  Screenshot,
  Quit,
  Undo,
  Redo,
};

struct KeyBinding {
  KeyAction action;
  const char* keys;   // as shown to the user: "Space", "Esc / Q"
  const char* what;   // what it does, a few words
  int codes[3];       // SDL_Keycode values; 0 ends the list
  unsigned mods = 0;  // kCtrl and kShift that must be held (Ctrl+Z)
};

// Modifier bits for KeyBinding::mods and action_for_key.
inline constexpr unsigned kCtrl = 1, kShift = 2;

// Which window a mouse action belongs to.
enum class Scope { Both, OneRobot, Coop };

struct MouseBinding {
  const char* input;  // "left-drag the target", "wheel"
  const char* what;
  Scope scope;
};

// The windows' key table (the same for one robot and for a cooperative scene).
std::span<const KeyBinding> key_bindings();
// The mouse actions; Scope says where each applies.
std::span<const MouseBinding> mouse_bindings();

// The action of an SDL key code (SDL_Keycode) with the modifiers held
// (kCtrl, kShift), None for an unbound key. A binding without Ctrl takes
// its key only while Ctrl is up, whatever Shift does (+ is Shift+= on
// some layouts); one with Ctrl needs exactly its modifiers.
KeyAction action_for_key(int sdl_keycode, unsigned mods = 0);

}  // namespace mm::app

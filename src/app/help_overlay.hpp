// F1's help: an ImGui window over the scene listing every key and mouse
// action of the window (bindings.hpp), as MuJoCo's simulate does. Its
// close button, like F1, hides it.
#pragma once

#include "app/bindings.hpp"
#include "app/view.hpp"

namespace mm::app {

// Call between NewFrame and Render. open: shown, cleared by the close
// button. scope: which window's mouse actions to list (OneRobot or Coop).
// Placed in the middle of the part of the window the panel leaves free.
void draw_help_overlay(bool& open, const View& view, Scope scope);

}  // namespace mm::app

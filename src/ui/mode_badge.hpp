// A controller mode as a coloured ImGui button (e blue, m orange, p green,
// t purple, as in the scene), with the modes around a transition. Shared by
// the single-robot panel and the cooperative one.
#pragma once

#include <imgui.h>

#include "core/control/mode.hpp"

namespace mm::ui {

// The mode table's sRGB colour (core/control/mode.hpp) as ImGui takes it.
ImVec4 mode_colour(Mode m);

void mode_badge(const ModeState& ms);

}  // namespace mm::ui

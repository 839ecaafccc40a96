// A controller mode as a coloured ImGui button (e blue, m orange, p green,
// t purple, as in the scene), with the modes around a transition. Shared by
// the single-robot panel and the cooperative one.
#pragma once

#include "core/control/mode.hpp"

namespace mm::ui {

void mode_badge(const ModeState& ms);

}  // namespace mm::ui

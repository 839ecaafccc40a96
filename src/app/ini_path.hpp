// Where Dear ImGui keeps the panel layout between runs:
// $XDG_CONFIG_HOME/mmsim/imgui.ini, else ~/.config/mmsim/imgui.ini. The
// directory is created if needed; empty when neither can be had (then the
// layout is not remembered, which is harmless).
#pragma once

#include <string>

namespace mm::app {

std::string imgui_ini_path();

}  // namespace mm::app

#include "ui/mode_badge.hpp"

#include <imgui.h>

#include <cstdio>

namespace mm::ui {

namespace {

// Indexed by Mode: e, m, p, t.
const ImVec4 kModeColors[4] = {
    {0.16f, 0.42f, 0.85f, 1},  // e
    {0.93f, 0.55f, 0.13f, 1},  // m
    {0.20f, 0.62f, 0.30f, 1},  // p
    {0.55f, 0.30f, 0.75f, 1},  // t
};

}  // namespace

void mode_badge(const ModeState& ms) {
  char text[32];
  if (ms.mode == Mode::T) {
    std::snprintf(text, sizeof text, " t (%c -> %c) ", mode_char(ms.from), mode_char(ms.to));
  } else {
    std::snprintf(text, sizeof text, "  %c  ", mode_char(ms.mode));
  }
  ImGui::PushStyleColor(ImGuiCol_Button, kModeColors[static_cast<int>(ms.mode)]);
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, kModeColors[static_cast<int>(ms.mode)]);
  ImGui::PushStyleColor(ImGuiCol_ButtonActive, kModeColors[static_cast<int>(ms.mode)]);
  ImGui::Button(text);
  ImGui::PopStyleColor(3);
}

}  // namespace mm::ui

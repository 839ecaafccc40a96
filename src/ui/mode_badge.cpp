#include "ui/mode_badge.hpp"

#include <imgui.h>

#include <cstdint>
#include <cstdio>

namespace mm::ui {

// ImGui colours are sRGB, as the table's are.
ImVec4 mode_colour(Mode m) {
  const std::uint32_t c = mode_info(m).srgb;
  return {((c >> 16) & 0xff) / 255.0f, ((c >> 8) & 0xff) / 255.0f, (c & 0xff) / 255.0f, 1.0f};
}

void mode_badge(const ModeState& ms) {
  char text[32];
  if (ms.mode == Mode::T) {
    std::snprintf(text, sizeof text, " t (%c -> %c) ", mode_char(ms.from), mode_char(ms.to));
  } else {
    std::snprintf(text, sizeof text, "  %c  ", mode_char(ms.mode));
  }
  const ImVec4 colour = mode_colour(ms.mode);
  ImGui::PushStyleColor(ImGuiCol_Button, colour);
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, colour);
  ImGui::PushStyleColor(ImGuiCol_ButtonActive, colour);
  ImGui::Button(text);
  ImGui::PopStyleColor(3);
}

}  // namespace mm::ui

#include "app/panel_dock.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName

#include <algorithm>

namespace mm::app {

void PanelDock::update(float display_w, float display_h) {
  // The panel's window exists from its first Begin, one frame in.
  ImGuiWindow* w = ImGui::FindWindowByName(kPanelWindowName);
  if (w == nullptr) return;
  const bool first = !seen_;
  seen_ = true;
  const float old_w = first ? display_w : last_w_, old_h = first ? display_h : last_h_;
  last_w_ = display_w;
  last_h_ = display_h;
  if (!first && display_w == old_w && display_h == old_h) return;
  constexpr float kSnap = 2.0f;  // [points] "touching the edge"
  const ImVec2 size = w->SizeFull;
  ImVec2 pos = w->Pos;
  // Docked right before: stay docked. Off-screen (an old layout): come back.
  if (pos.x + size.x >= old_w - kSnap || pos.x + size.x > display_w) pos.x = display_w - size.x;
  pos.x = std::max(pos.x, 0.0f);
  pos.y = std::clamp(pos.y, 0.0f, std::max(0.0f, display_h - 40.0f));
  ImGui::SetWindowPos(kPanelWindowName, pos);
  // Full height before: stay full height.
  if (pos.y <= kSnap && size.y >= old_h - kSnap) {
    ImGui::SetWindowSize(kPanelWindowName, ImVec2(size.x, display_h));
  }
}

}  // namespace mm::app

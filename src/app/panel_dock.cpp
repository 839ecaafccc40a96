#include "app/panel_dock.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName

#include <algorithm>

namespace mm::app {

void PanelDock::update(float display_w, float display_h, float dock_w) {
  // The panel's window exists from its first Begin, one frame in.
  ImGuiWindow* w = ImGui::FindWindowByName(kPanelWindowName);
  if (w == nullptr) return;
  const bool first = !seen_;
  seen_ = true;
  const float old_w = last_w_, old_h = last_h_;
  last_w_ = display_w;
  last_h_ = display_h;
  if (!first && display_w == old_w && display_h == old_h) return;
  constexpr float kSnap = 2.0f;  // [points] "touching the edge"
  const ImVec2 size = w->SizeFull;
  const ImVec2 pos = w->Pos;
  const bool was_docked = !first && pos.x + size.x >= old_w - kSnap && pos.y <= kSnap && size.y >= old_h - kSnap;
  const bool fits = pos.x >= 0.0f && pos.y >= 0.0f && pos.x + size.x <= display_w && pos.y + size.y <= display_h;
  if (!first && !was_docked && fits) return;  // floated by the user, and still in the window
  ImGui::SetWindowPos(kPanelWindowName, ImVec2(display_w - dock_w, 0.0f));
  ImGui::SetWindowSize(kPanelWindowName, ImVec2(dock_w, display_h));
}

}  // namespace mm::app

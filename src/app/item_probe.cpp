#include "app/item_probe.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>

#include "app/panel_dock.hpp"

namespace mm::app {

void ItemProbe::before_panel() {
  if (done_) return;
  ImGuiWindow* w = ImGui::FindWindowByName(kPanelWindowName);
  if (w == nullptr) return;  // the panel's first frame has not happened yet
  id_ = ImHashStr("##v", 0, ImHashStr(keys_[next_].c_str(), 0, w->ID));
  ImGui::SetFocusID(id_, w);
  armed_ = true;
}

void ItemProbe::after_panel() {
  if (done_ || !armed_) return;
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGuiWindow* w = ImGui::FindWindowByName(kPanelWindowName);
  const char* key = keys_[next_].c_str();
  bool finished = false;
  if (w != nullptr && g.NavId == id_ && g.NavIdIsAlive) {
    const ImRect r = ImGui::WindowRectRelToAbs(w, w->NavRectRel[0]);
    std::printf("mmsim: item %s at %.1f %.1f %.1f %.1f\n", key, r.Min.x, r.Min.y, r.Max.x, r.Max.y);
    std::fflush(stdout);
    finished = true;
  } else if (++tries_ >= 5) {
    std::printf("mmsim: item %s not found in the panel\n", key);
    std::fflush(stdout);
    finished = true;
  }
  if (!finished) return;
  armed_ = false;
  tries_ = 0;
  done_ = ++next_ >= keys_.size();
  if (done_) ImGui::FocusWindow(nullptr);  // no keyboard focus left behind
}

}  // namespace mm::app

#include "app/help_overlay.hpp"

#include <imgui.h>

#include <algorithm>

#include "scene/markings.hpp"
#include "ui/panel_widgets.hpp"

namespace mm::app {

namespace {

// One two-column table: the input, then what it does, wrapped at spaces
// to `wrap` points when it is > 0.
template <class Rows, class Input, class What>
void table(const char* id, const Rows& rows, Input input, What what, float wrap = 0.0f) {
  // Columns as wide as their text: the window sizes itself to the table.
  const ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  if (!ImGui::BeginTable(id, 2, flags)) return;
  for (const auto& row : rows) {
    const char* in = input(row);
    if (in == nullptr) continue;
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(in);
    ImGui::TableSetColumnIndex(1);
    if (wrap > 0.0f) {
      ui::text_wrapped(what(row), wrap);
    } else {
      ImGui::TextUnformatted(what(row));
    }
  }
  ImGui::EndTable();
}

}  // namespace

void draw_help_overlay(bool& open, const View& view, Scope scope) {
  if (!open) return;
  const ImGuiIO& io = ImGui::GetIO();
  // The free part of the window [window points]: left of the panel.
  const float free_width = io.DisplaySize.x - static_cast<float>(view.panel_px / view.scale.x());
  ImGui::SetNextWindowPos(ImVec2(0.5f * free_width, 0.5f * io.DisplaySize.y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("Keys and mouse (F1 hides)###help", &open, flags)) {
    ImGui::TextUnformatted("Keys");
    table(
        "##keys", key_bindings(), [](const KeyBinding& b) { return b.keys; },
        [](const KeyBinding& b) { return b.what; });
    ImGui::Spacing();
    ImGui::TextUnformatted("Mouse");
    table(
        "##mouse", mouse_bindings(),
        [scope](const MouseBinding& b) { return b.scope == Scope::Both || b.scope == scope ? b.input : nullptr; },
        [](const MouseBinding& b) { return b.what; });
    ImGui::Spacing();
    ImGui::TextUnformatted("In the scene");
    table(
        "##scene", scene::kSceneMarkings, [](const scene::Marking& m) { return m.mark; },
        [](const scene::Marking& m) { return m.meaning; }, std::min(420.0f, 0.5f * free_width));
    ImGui::Spacing();
    ImGui::TextDisabled("Keys go to the panel while one of its fields is being typed into.");
  }
  ImGui::End();
}

}  // namespace mm::app

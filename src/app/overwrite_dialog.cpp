#include "app/overwrite_dialog.hpp"

#include <imgui.h>

namespace mm::app {

namespace {
// The ID stays the same whatever the file, so that an open dialog is found again.
constexpr const char* kTitle = "Save scenario###overwrite";
}  // namespace

void OverwriteDialog::ask(std::string path) {
  path_ = std::move(path);
  open_next_ = true;
}

OverwriteDialog::Answer OverwriteDialog::draw() {
  if (open_next_) {
    ImGui::OpenPopup(kTitle);
    open_next_ = false;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  Answer answer = Answer::None;
  if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Overwrite %s?", path_.c_str());
    const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                       ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
    if (ImGui::Button("Yes") || enter) answer = Answer::Yes;
    ImGui::SameLine();
    if (ImGui::Button("No") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) answer = Answer::No;
    if (answer != Answer::None) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return answer;
}

}  // namespace mm::app

#include "ui/run_controls.hpp"

#include <imgui.h>

namespace mm::ui {

void run_controls(bool paused, double& speed, PanelRequests& r) {
  if (ImGui::Button(paused ? "Run" : "Pause")) r.toggle_pause = true;
  ImGui::SameLine();
  if (ImGui::Button("Step")) r.step = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset")) r.reset = true;
  ImGui::SameLine();
  float value = static_cast<float>(speed);
  // The number beside the slider, not on it: x1.0 sits mid-track, where the
  // handle would cover it.
  ImGui::SetNextItemWidth(100);
  if (ImGui::SliderFloat("##speed", &value, 0.1f, 10.0f, "", ImGuiSliderFlags_Logarithmic)) speed = value;
  ImGui::SameLine();
  ImGui::Text("x%.1f speed", speed);
}

}  // namespace mm::ui

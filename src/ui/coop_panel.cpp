#include "ui/coop_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/mode_badge.hpp"
#include "ui/run_controls.hpp"

namespace mm::ui {

namespace {

const ImVec4 kRed{0.85f, 0.15f, 0.15f, 1};
const ImVec4 kAmber{0.8f, 0.5f, 0.0f, 1};

void simulation_section(const Run& sim, CoopPanelModel& m, PanelRequests& r) {
  if (!ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  run_controls(m.paused, m.speed, r);
  ImGui::Text("t = %.3f s   frame %.1f ms", sim.time(), m.frame_ms);
  if (m.sim_lagging) ImGui::TextColored(kRed, "the sim cannot keep up at x%.1f", m.speed);
}

void path_section(const Run& sim) {
  if (!ImGui::CollapsingHeader("Object path", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const double length = sim.spec().transport->object_path.total_length();
  ImGui::Text("s = %.3f / %.3f m", std::min(sim.path_s(), length), length);
  ImGui::SameLine();
  const PathState state = path_state(sim);
  const char* name = path_state_name(state);
  if (state == PathState::Held) {
    ImGui::TextColored(kAmber, "%s", name);
  } else {
    ImGui::TextUnformatted(name);
  }
  ImGui::Text("rate %.3f of %.3g m/s", sim.path_rate(), sim.spec().transport->object_path.speed);
  ImGui::TextWrapped("s advances only while every robot is in e or in the first half of e -> t.");
  const Pose2 ref = sim.reference_pose(), fit = sim.fitted_pose();
  ImGui::Text("object off its reference %.4f m", (fit.p - ref.p).norm());
}

void robots_section(const Run& sim) {
  if (!ImGui::CollapsingHeader("Robots", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (int i = 0; i < sim.num_robots(); ++i) {
    const Simulation& r = sim.robot(i);
    const Kinematics& k = r.kinematics();
    const ControllerParams& p = r.controller().params();
    ImGui::PushID(i);
    ImGui::Text("robot %d", i);
    ImGui::SameLine();
    mode_badge(r.mode());
    ImGui::SameLine();
    ImGui::Text("error %.4f m", r.tracking_error());
    // Red past the switching threshold (e leaves there), as the overlay.
    const double jpinv = k.jpinv();
    ImGui::TextColored(jpinv > p.rho_switch ? kRed : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                       "  ||J+|| %.3f (rho' %.3g, rho %.3g)", jpinv, p.rho_switch, p.rho);
    ImGui::TextColored(k.d_feas < p.eps_e_switch ? kRed : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                       "  d(q,F^c) %.3f (eps^e' %.3g, eps^e %.3g)", k.d_feas, p.eps_e_switch, p.eps_e);
    ImGui::PopID();
  }
}

}  // namespace

PathState path_state(const Run& sim) {
  if (sim.path_finished()) return PathState::Finished;
  return sim.path_rate() > 0.0 ? PathState::Moving : PathState::Held;
}

const char* path_state_name(PathState s) {
  switch (s) {
    case PathState::Moving: return "moving";
    case PathState::Held: return "held (a robot is out of e)";
    case PathState::Finished: return "at the end";
  }
  return "";
}

PanelRequests draw_coop_panel(const Run& sim, CoopPanelModel& m, float width, float height) {
  PanelRequests r;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("mmsim");
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", key_help());
  ImGui::TextWrapped("%s: %d robots carry one object; set parameters with --set robots.I.KEY.",
                     sim.spec().name.c_str(), sim.num_robots());
  ImGui::PopStyleColor();
  if (!m.status.empty()) ImGui::TextWrapped("%s", m.status.c_str());
  simulation_section(sim, m, r);
  path_section(sim);
  robots_section(sim);
  ImGui::End();
  return r;
}

}  // namespace mm::ui

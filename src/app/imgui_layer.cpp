#include "app/imgui_layer.hpp"

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>
#include <imgui_internal.h>  // the window list, for window_at

#include <stdexcept>

#include "app/ini_path.hpp"
#include "render/font.hpp"
#include "ui/panel.hpp"

namespace mm::app {

ImGuiLayer::ImGuiLayer(const Window& window) : ini_path_(imgui_ini_path()) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_path_.empty() ? nullptr : ini_path_.c_str();
  // Every number is a drag field (ui/panel.cpp): a click without a drag
  // types into it, as a Ctrl+click or a double-click does.
  io.ConfigDragClickToInputText = true;
  ImGui::StyleColorsLight();
  // The notation's glyphs (ρ', εᵉ', ‖J⁺‖), or ProggyClean without the file.
  render::add_notation_font(*io.Fonts, ui::kPanelFontPx, false);
  if (!ImGui_ImplSDL2_InitForOpenGL(window.sdl(), window.gl_context()) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    throw std::runtime_error("Dear ImGui backends failed to initialise");
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();  // writes the ini
}

void ImGuiLayer::begin_events() {
  key_went_down_ = false;
  for (const SDL_Event& e : held_) forward(e);
  held_.clear();
}

void ImGuiLayer::process(const SDL_Event& event) {
  if (event.type == SDL_MOUSEMOTION) {
    pointer_x_ = static_cast<float>(event.motion.x);
    pointer_y_ = static_cast<float>(event.motion.y);
    have_pointer_ = true;
  } else if (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_LEAVE) {
    have_pointer_ = false;  // the backend then says the pointer is outside
  }
  if (event.type == SDL_KEYDOWN) {
    key_went_down_ = true;
  } else if (event.type == SDL_KEYUP && key_went_down_) {
    held_.push_back(event);
    return;
  }
  forward(event);
}

void ImGuiLayer::forward(const SDL_Event& event) {
  ImGui_ImplSDL2_ProcessEvent(&event);
  if (event.type == SDL_KEYDOWN || event.type == SDL_KEYUP) {
    // The backend reads the modifiers as they are now, after every pending
    // event; a held-back release needs them as they were at the event.
    ImGuiIO& io = ImGui::GetIO();
    const Uint16 mod = event.key.keysym.mod;
    io.KeyShift = (mod & KMOD_SHIFT) != 0;
    io.KeyCtrl = (mod & KMOD_CTRL) != 0;
    io.KeyAlt = (mod & KMOD_ALT) != 0;
    io.KeySuper = (mod & KMOD_GUI) != 0;
  }
}

void ImGuiLayer::new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  // The backend reads SDL's global mouse state, which SDL refreshes only on
  // raw input events; a warped pointer (xdotool, some remote desktops)
  // sends none, so a drag field would not move and a tooltip would show one
  // move late. The window's own motion events have the pointer: they come
  // while it is inside the window, or outside with a button held (captured).
  ImGuiIO& io = ImGui::GetIO();
  if (have_pointer_) io.MousePos = ImVec2(pointer_x_, pointer_y_);
  ImGui::NewFrame();
}

void ImGuiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

bool ImGuiLayer::window_at(const Vec2& point) const {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const ImVec2 p(static_cast<float>(point.x()), static_cast<float>(point.y()));
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->WasActive || w->Hidden) continue;
    if (w->Rect().Contains(p)) return true;
  }
  return false;
}

}  // namespace mm::app

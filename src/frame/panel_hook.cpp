#include "frame/panel_hook.hpp"

#include <GL/osmesa.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "core/sim/simulation.hpp"
#include "render/font.hpp"
#include "scene/run_scene.hpp"
#include "ui/panel.hpp"

namespace mm::frame {

namespace {

// The window's panel, drawn read-only into each frame with Dear ImGui's
// OpenGL 3 backend (built with a custom loader, so it runs on OSMesa).
class HeadlessPanel {
 public:
  HeadlessPanel(const Run& run, std::vector<std::string> print_items, const std::vector<std::string>& sections)
      : sim_(run), print_items_(std::move(print_items)) {
    ctx_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(ctx_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // frames must not depend on a layout file
    ImGui::StyleColorsLight();
    render::add_notation_font(*io.Fonts, ui::kPanelFontPx, false);  // as the window's panel
    model_.interactive = false;
    for (const std::string& name : sections) model_.offline_sections.push_back(ui::find_panel_section(name)->title);
  }
  ~HeadlessPanel() {
    ImGui::SetCurrentContext(ctx_);
    // The GL objects die with their context; free them here only if it is
    // still current.
    if (backend_ && OSMesaGetCurrentContext() != nullptr) ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(ctx_);
  }
  HeadlessPanel(const HeadlessPanel&) = delete;
  HeadlessPanel& operator=(const HeadlessPanel&) = delete;

  void draw(int width, int height) {
    ImGui::SetCurrentContext(ctx_);
    if (!backend_) backend_ = ImGui_ImplOpenGL3_Init("#version 330 core");
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 30.0f;
    sync_drafts(sim_, model_);  // read-only: show the parameters in force
    record_plots(sim_, model_);
    const float panel_w = ui::panel_width_for(width);
    // The first frame lays the window out twice, so auto-sized widgets settle.
    ui::ItemRects rects;
    for (int pass = 0; pass < (frames_ == 0 ? 2 : 1); ++pass) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      model_.item_rects = frames_ == 0 ? &rects : nullptr;
      ui::draw_panel(sim_, model_, panel_w, static_cast<float>(height));
      model_.item_rects = nullptr;
      ImGui::Render();
    }
    if (frames_ == 0) {
      print_items(rects);
      warn_if_cut(rects, height);
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frames_;
  }

 private:
  void print_items(const ui::ItemRects& rects) const {
    for (const std::string& key : print_items_) {
      const auto at = rects.find(key);
      if (at == rects.end()) {
        std::printf("mmsim-headless: item %s not found in the panel\n", key.c_str());
      } else {
        const ui::ItemRect& r = at->second;
        std::printf("mmsim-headless: item %s at %.1f %.1f %.1f %.1f\n", key.c_str(), r.x0, r.y0, r.x1, r.y1);
      }
    }
    std::fflush(stdout);
  }

  // A frame cannot scroll: say so when the panel's content runs past it.
  static void warn_if_cut(const ui::ItemRects& rects, int height) {
    const auto end = rects.find("panel.end");
    if (end == rects.end() || end->second.y1 <= static_cast<float>(height)) return;
    std::fprintf(stderr,
                 "mmsim-headless: note: the panel's content ends at y = %.0f px, below the %d px frame, so its last "
                 "rows are cut off; choose fewer sections with --panel-sections, or a taller --size\n",
                 end->second.y1, height);
  }

  const Run& sim_;  // the run drawn
  std::vector<std::string> print_items_;
  ui::PanelModel model_;
  ImGuiContext* ctx_ = nullptr;
  bool backend_ = false;
  long frames_ = 0;
};

}  // namespace

PanelHook make_panel_hook(const Run& run, const std::vector<std::string>& print_items,
                          const std::vector<std::string>& sections) {
  auto panel = std::make_shared<HeadlessPanel>(run, print_items, sections);
  return [panel](int width, int height) { panel->draw(width, height); };
}

scene::Camera frame_camera(const Run& run, int width, int height, bool panel) {
  if (!panel) return scene::fit_run_camera(run, width, height);
  const int panel_w = static_cast<int>(ui::panel_width_for(width));
  scene::Camera cam = scene::fit_run_camera(run, width - panel_w, height);
  cam.center.x() += 0.5 * panel_w / cam.pixels_per_meter;
  cam.width = width;
  return cam;
}

}  // namespace mm::frame

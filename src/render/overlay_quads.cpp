#include "render/overlay_quads.hpp"

namespace mm::render {

void collect_overlay(const scene::Scene& scene, const scene::Camera& camera, const Font& font,
                     std::vector<QuadInstance>& out) {
  out.clear();
  for (const scene::ScreenRect& r : scene.screen_rects) {
    out.push_back(font.solid(r.min.x, r.min.y, r.max.x, r.max.y, r.color));
  }
  for (const scene::Label& label : scene.labels) {
    float x = label.at.x, y = label.at.y;
    if (!label.screen) {
      const Vec2 px = camera.to_pixels(Vec2(label.at.x, label.at.y));
      x = static_cast<float>(px.x());
      y = static_cast<float>(px.y());
    }
    font.layout(label.text, label.size, x, y, label.color, out);
  }
}

}  // namespace mm::render

// Draws a scene::Scene with OpenGL 3.3 core into the current framebuffer:
// every shape as an anti-aliased signed-distance quad, from one instance
// buffer in layer order (render/shape_instances.hpp) with one instanced
// draw per run of a kind, then the screen rects and labels in one more
// draw (render/overlay_quads.hpp). Scene colours are linear; the
// framebuffer receives them sRGB-encoded.
//
// How scene items are read, where scene.hpp leaves a choice:
// - strokes of discs, boxes and ellipses are centred on the outline;
// - an arc with a1 < a0 covers the same angles clockwise; a sweep of 2 pi
//   or more is a full ring; its ends are round;
// - within a layer: boxes, ellipses, capsules, arcs, then discs;
// - a label's `at` is the top-left corner of its text box; its size snaps
//   to 13, 26 or 39 px and '\n' starts a new line (render/font.hpp).
//
// The caller owns the context (OSMesa headless, SDL in the window) and
// keeps it current from init() to destruction. After the first frames of a
// scene of steady size, draw() and read_pixels() do not allocate.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/font.hpp"
#include "render/instanced_quads.hpp"
#include "render/quad_instance.hpp"
#include "render/shader_program.hpp"
#include "render/shape_instances.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace mm::render {

class Renderer {
 public:
  Renderer() = default;
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Compiles the shaders and uploads the font; throws std::runtime_error.
  void init();
  // Clears to scene.clear and draws the scene into a viewport of
  // camera.width x camera.height pixels at the framebuffer's origin.
  void draw(const scene::Scene& scene, const scene::Camera& camera);
  // The last viewport as RGBA, 4 bytes a pixel, rows bottom to top (GL
  // order). Waits for the drawing to finish.
  void read_pixels(std::vector<std::uint8_t>& rgba) const;

  const Font& font() const { return font_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Font font_;
  struct ShapeProgram {
    ShaderProgram program;
    int center = -1, scale = -1, ppm = -1;  // uniform locations
  };
  std::array<ShapeProgram, kShapeKinds> shape_programs_;  // by ShapeKind
  ShapeProgram line_program_;                             // grid hairlines
  int line_pass_ = -1;                                    // uniform location
  ShaderProgram text_program_;
  InstancedQuads shape_quads_, overlay_quads_;
  unsigned atlas_texture_ = 0;
  int text_viewport_ = -1;
  std::vector<ShapeInstance> shapes_;  // reused every frame
  std::vector<ShapeRun> runs_;         // reused every frame
  std::vector<QuadInstance> overlay_;  // reused every frame
  int width_ = 0, height_ = 0;
};

}  // namespace mm::render

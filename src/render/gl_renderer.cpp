#include "render/gl_renderer.hpp"

#include <stdexcept>
#include <string>

#include "render/gl.hpp"
#include "render/overlay_quads.hpp"
#include "render/shader_sources.hpp"
#include "render/srgb.hpp"

namespace mm::render {

namespace {
// The widest grid line drawn as GL_LINES [px]; a wider one gets only this many rows.
constexpr int kLinePasses = 2;
}  // namespace

Renderer::~Renderer() {
  if (atlas_texture_ != 0) glDeleteTextures(1, &atlas_texture_);
}

void Renderer::init() {
  for (int kind = 0; kind < kShapeKinds; ++kind) {
    ShapeProgram& sp = shape_programs_[static_cast<size_t>(kind)];
    sp.program.build("shape", kShapeVertSource, kShapeFragSource, "#define SHAPE_KIND " + std::to_string(kind) + "\n");
    sp.center = sp.program.uniform("u_center");
    sp.scale = sp.program.uniform("u_scale");
    sp.ppm = sp.program.uniform("u_ppm");
  }
  line_program_.program.build("line", kLineVertSource, kLineFragSource);
  line_program_.center = line_program_.program.uniform("u_center");
  line_program_.scale = line_program_.program.uniform("u_scale");
  line_program_.ppm = line_program_.program.uniform("u_ppm");
  line_pass_ = line_program_.program.uniform("u_pass");
  text_program_.build("text", kTextVertSource, kTextFragSource);
  text_viewport_ = text_program_.uniform("u_viewport");
  text_program_.use();
  glUniform1i(text_program_.uniform("u_atlas"), 0);

  shape_quads_.init();
  overlay_quads_.init();

  glGenTextures(1, &atlas_texture_);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font_.atlas_width(), font_.atlas_height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               font_.atlas_pixels());
  // Glyphs land texel-on-pixel and the white texel under a stretched
  // rectangle is white all around, so nearest gives the same pixels as
  // linear; llvmpipe's nearest is one fetch per fragment instead of four.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw std::runtime_error("renderer setup failed: GL error 0x" + std::to_string(error));
  }
  shapes_.reserve(1024);
  runs_.reserve(64);
  overlay_.reserve(4096);
}

void Renderer::draw(const scene::Scene& scene, const scene::Camera& camera) {
  width_ = camera.width;
  height_ = camera.height;
  glViewport(0, 0, width_, height_);
  // Whatever drew last (the ImGui panel) may have left these on; the
  // shaders encode sRGB themselves.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glClearColor(linear_to_srgb(scene.clear.r), linear_to_srgb(scene.clear.g), linear_to_srgb(scene.clear.b),
               scene.clear.a);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  // Straight alpha in colour; alpha accumulates as coverage.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  collect_shapes(scene, shapes_, runs_);
  shape_quads_.upload(shapes_.data(), shapes_.size());
  const auto ppm = static_cast<float>(camera.pixels_per_meter);
  for (const ShapeProgram* p = shape_programs_.data(); p != shape_programs_.data() + kShapeKinds + 1; ++p) {
    const ShapeProgram& sp = p == shape_programs_.data() + kShapeKinds ? line_program_ : *p;
    sp.program.use();
    glUniform2f(sp.center, static_cast<float>(camera.center.x()), static_cast<float>(camera.center.y()));
    glUniform2f(sp.scale, 2.0f * ppm / static_cast<float>(width_), 2.0f * ppm / static_cast<float>(height_));
    glUniform1f(sp.ppm, ppm);
  }
  for (const ShapeRun& run : runs_) {
    if (run.line) {
      line_program_.program.use();
      // Grid lines are 1 or 2 px wide (scene/grid.cpp): one pass per pixel.
      for (int pass = 0; pass < kLinePasses; ++pass) {
        glUniform1f(line_pass_, static_cast<float>(pass));
        shape_quads_.draw_lines(run.first, run.count);
      }
      continue;
    }
    shape_programs_[static_cast<size_t>(run.kind)].program.use();
    shape_quads_.draw(run.first, run.count);
  }

  collect_overlay(scene, camera, font_, overlay_);
  overlay_quads_.upload(overlay_.data(), overlay_.size());
  text_program_.use();
  glUniform2f(text_viewport_, static_cast<float>(width_), static_cast<float>(height_));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  overlay_quads_.draw(0, overlay_.size());
}

void Renderer::read_pixels(std::vector<std::uint8_t>& rgba) const {
  rgba.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

}  // namespace mm::render

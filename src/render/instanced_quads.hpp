// A vertex array whose only attributes are per instance: three vec4s
// (locations 0..2, divisor 1). Each instance is one quad, a 4-vertex
// triangle strip whose corners the vertex shader takes from gl_VertexID.
// Needs a current GL context for its whole life.
#pragma once

#include <cstddef>

namespace mm::render {

class InstancedQuads {
 public:
  InstancedQuads() = default;
  ~InstancedQuads();
  InstancedQuads(const InstancedQuads&) = delete;
  InstancedQuads& operator=(const InstancedQuads&) = delete;

  void init();
  // Uploads count instances of 12 floats. The buffer only grows, so steady
  // frames reuse its storage.
  void upload(const void* instances, size_t count);
  // Draws instances first .. first + count - 1 of the last upload with the
  // program in use.
  void draw(size_t first, size_t count);
  // The same instances as GL_LINES, 2 vertices each (gl_VertexID 0, 1).
  void draw_lines(size_t first, size_t count);

 private:
  void point_attributes(size_t first);
  unsigned vao_ = 0, vbo_ = 0;
  size_t capacity_bytes_ = 0;
};

}  // namespace mm::render

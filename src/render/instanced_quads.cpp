#include "render/instanced_quads.hpp"

#include "render/gl.hpp"

namespace mm::render {

namespace {
constexpr GLsizei kStride = 12 * sizeof(float);
}

InstancedQuads::~InstancedQuads() {
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

void InstancedQuads::init() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (GLuint i = 0; i < 3; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribDivisor(i, 1);
  }
  point_attributes(0);
  glBindVertexArray(0);
}

// GL 3.3 has no base instance: a sub-range starts where the attribute
// pointers start.
void InstancedQuads::point_attributes(size_t first) {
  const size_t base = first * kStride;
  for (GLuint i = 0; i < 3; ++i) {
    glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<const void*>(base + static_cast<size_t>(i) * 4 * sizeof(float)));
  }
}

void InstancedQuads::upload(const void* instances, size_t count) {
  if (count == 0) return;
  const size_t bytes = count * kStride;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (bytes > capacity_bytes_) {
    // Grow with headroom, so that a slowly growing scene (a trail)
    // reallocates rarely.
    capacity_bytes_ = bytes + bytes / 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_bytes_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), instances);
}

void InstancedQuads::draw(size_t first, size_t count) {
  if (count == 0) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  point_attributes(first);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
  glBindVertexArray(0);
}

void InstancedQuads::draw_lines(size_t first, size_t count) {
  if (count == 0) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  point_attributes(first);
  glDrawArraysInstanced(GL_LINES, 0, 2, static_cast<GLsizei>(count));
  glBindVertexArray(0);
}

}  // namespace mm::render

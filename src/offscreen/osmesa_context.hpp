// An off-screen OpenGL 3.3 core context (Mesa's OSMesa, llvmpipe) drawing
// into a plain RGBA buffer in memory: no display, no window system.
#pragma once

#include <cstdint>
#include <vector>

namespace mm::offscreen {

class OsMesaContext {
 public:
  // Creates the context and makes it current with a width x height buffer;
  // throws std::runtime_error.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // A new buffer size (e.g. for the plot after the frames); keeps every GL
  // object, and the context current.
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* context_ = nullptr;  // OSMesaContext
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace mm::offscreen

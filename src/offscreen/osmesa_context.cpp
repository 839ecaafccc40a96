#include "offscreen/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace mm::offscreen {

OsMesaContext::OsMesaContext(int width, int height) {
  // clang-format off
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 0,  // 2-D: no depth, stencil or accumulation
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  // clang-format on
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error("cannot create an OSMesa OpenGL 3.3 core context");
  }
  resize(width, height);
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("bad OSMesa buffer size");
  buffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw std::runtime_error("cannot make the OSMesa context current at " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  width_ = width;
  height_ = height;
}

}  // namespace mm::offscreen

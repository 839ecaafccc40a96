#include "app/png_file.hpp"

#include <stdexcept>

#include "core/util/atomic_file.hpp"
#include "render/png_encoder.hpp"

namespace mm::app {

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
  if (width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * height * 4) {
    throw std::runtime_error("write_png: no pixels for " + path);
  }
  std::vector<std::uint8_t> png;
  render::encode_png(rgba.data(), width, height, png);
  AtomicFile file(path);
  file.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  file.commit();
}

}  // namespace mm::app

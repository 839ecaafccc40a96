// Reads a PNG back with libpng's simplified API, as RGBA, rows top to
// bottom: the check that a file is a valid PNG of some size.
#pragma once

#include <png.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mm::test {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
  std::string error;               // empty when the file decoded

  const std::uint8_t* at(int x, int y) const {
    return rgba.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + x) * 4;
  }
};

inline Image read_png(const std::string& path) {
  Image img;
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) {
    img.error = im.message;
    return img;
  }
  im.format = PNG_FORMAT_RGBA;
  img.rgba.resize(PNG_IMAGE_SIZE(im));
  if (!png_image_finish_read(&im, nullptr, img.rgba.data(), 0, nullptr)) {
    img.error = im.message;
    png_image_free(&im);
    return img;
  }
  img.width = static_cast<int>(im.width);
  img.height = static_cast<int>(im.height);
  return img;
}

}  // namespace mm::test

#include "render/png_encoder.hpp"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <stdexcept>
#include <string>

namespace mm::render {

namespace {

struct Encoder {
  std::vector<std::uint8_t>* out = nullptr;
  const char* error = nullptr;
};

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* enc = static_cast<Encoder*>(png_get_io_ptr(png));
  enc->out->insert(enc->out->end(), data, data + length);
}

void on_flush(png_structp) {}

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* enc = static_cast<Encoder*>(png_get_error_ptr(png));
  enc->error = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Kept apart from any C++ object with a destructor: libpng reports errors
// by longjmp, which must not cross one.
bool encode(png_structp png, png_infop info, const std::uint8_t* rgba, int width, int height, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows are RGBA: drop the A
  const size_t stride = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    // PNG row y is GL row height-1-y.
    rows[y] = const_cast<png_bytep>(rgba + static_cast<size_t>(height - 1 - y) * stride);
  }
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out) {
  out.clear();
  Encoder enc{&out, nullptr};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &enc, on_error, on_warning);
  if (png == nullptr) throw std::runtime_error("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create an info struct");
  }
  png_set_write_fn(png, &enc, on_write, on_flush);
  thread_local std::vector<png_bytep> rows;  // reused by each encoding thread
  rows.resize(static_cast<size_t>(height));
  const bool ok = encode(png, info, rgba_bottom_up, width, height, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) {
    throw std::runtime_error(std::string("libpng: ") + (enc.error ? enc.error : "encoding failed"));
  }
}

}  // namespace mm::render

#include "app/png_file.hpp"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

#include "core/util/atomic_file.hpp"

namespace mm::app {

namespace {

struct Sink {
  std::vector<std::uint8_t> bytes;
  const char* error = nullptr;
};

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->bytes.insert(sink->bytes.end(), data, data + length);
}

void on_flush(png_structp) {}

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  static_cast<Sink*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// No object with a destructor lives in this frame: libpng reports errors
// by longjmp, which must not cross one.
bool encode(png_structp png, png_infop info, const std::uint8_t* rgba, int width, int height,
            png_bytep* rows) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // rows are RGBA: drop the A (frames are opaque)
  const size_t stride = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    // PNG rows go top to bottom, GL rows bottom to top.
    rows[y] = const_cast<png_bytep>(rgba + static_cast<size_t>(height - 1 - y) * stride);
  }
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
  if (width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * height * 4) {
    throw std::runtime_error("write_png: no pixels for " + path);
  }
  Sink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) throw std::runtime_error("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create an info struct");
  }
  png_set_write_fn(png, &sink, on_write, on_flush);
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  const bool ok = encode(png, info, rgba.data(), width, height, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("libpng: ") + (sink.error ? sink.error : "encoding failed"));

  AtomicFile file(path);
  file.stream().write(reinterpret_cast<const char*>(sink.bytes.data()),
                      static_cast<std::streamsize>(sink.bytes.size()));
  file.commit();
}

}  // namespace mm::app

#include "render/png_encoder.hpp"

#include <png.h>
#include <spng.h>
#include <zlib.h>

#include <csetjmp>
#include <memory>
#include <stdexcept>
#include <string>

namespace mm::render {

namespace {

int zlib_strategy(DeflateStrategy s) {
  switch (s) {
    case DeflateStrategy::Rle:
      return Z_RLE;
    case DeflateStrategy::Filtered:
      return Z_FILTERED;
    case DeflateStrategy::Default:
      break;
  }
  return Z_DEFAULT_STRATEGY;
}

// ---- libpng ----

struct LibpngSink {
  std::vector<std::uint8_t>* out = nullptr;
  const char* error = nullptr;
};

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<LibpngSink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + length);
}

void on_flush(png_structp) {}

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<LibpngSink*>(png_get_error_ptr(png));
  sink->error = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

int libpng_filter(PngFilter f) {
  switch (f) {
    case PngFilter::None:
      return PNG_FILTER_NONE;
    case PngFilter::Sub:
      return PNG_FILTER_SUB;
    case PngFilter::Up:
      return PNG_FILTER_UP;
    case PngFilter::All:
      break;
  }
  return PNG_ALL_FILTERS;
}

// Kept apart from any C++ object with a destructor: libpng reports errors
// by longjmp, which must not cross one.
bool libpng_encode(png_structp png, png_infop info, const std::uint8_t* rgba, int width, int height,
                   const PngSettings& s, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, s.level);
  png_set_compression_strategy(png, zlib_strategy(s.strategy));
  png_set_filter(png, PNG_FILTER_TYPE_BASE, libpng_filter(s.filter));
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

void encode_libpng(const std::uint8_t* rgba, int width, int height, const PngSettings& s,
                   std::vector<std::uint8_t>& out) {
  LibpngSink sink{&out, nullptr};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) throw std::runtime_error("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create an info struct");
  }
  png_set_write_fn(png, &sink, on_write, on_flush);
  thread_local std::vector<png_bytep> rows;  // reused by each encoding thread
  rows.resize(static_cast<size_t>(height));
  const bool ok = libpng_encode(png, info, rgba, width, height, s, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("libpng: ") + (sink.error ? sink.error : "encoding failed"));
}

// ---- libspng ----

int spng_filter(PngFilter f) {
  switch (f) {
    case PngFilter::None:
      return SPNG_FILTER_CHOICE_NONE;
    case PngFilter::Sub:
      return SPNG_FILTER_CHOICE_SUB;
    case PngFilter::Up:
      return SPNG_FILTER_CHOICE_UP;
    case PngFilter::All:
      break;
  }
  return SPNG_FILTER_CHOICE_ALL;
}

int on_spng_write(spng_ctx*, void* user, void* data, size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(user);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + length);
  return 0;
}

struct SpngFree {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

void check_spng(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("libspng: ") + what + ": " + spng_strerror(rc));
}

void encode_libspng(const std::uint8_t* rgba, int width, int height, const PngSettings& s,
                    std::vector<std::uint8_t>& out) {
  const std::unique_ptr<spng_ctx, SpngFree> ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error("libspng: cannot create an encoder");
  spng_ctx* c = ctx.get();
  check_spng(spng_set_png_stream(c, on_spng_write, &out), "set the output");
  check_spng(spng_set_option(c, SPNG_IMG_COMPRESSION_LEVEL, s.level), "set the level");
  check_spng(spng_set_option(c, SPNG_IMG_COMPRESSION_STRATEGY, zlib_strategy(s.strategy)), "set the strategy");
  check_spng(spng_set_option(c, SPNG_FILTER_CHOICE, spng_filter(s.filter)), "set the filter");
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(width);
  ihdr.height = static_cast<std::uint32_t>(height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  check_spng(spng_set_ihdr(c, &ihdr), "set the header");
  check_spng(spng_encode_image(c, nullptr, 0, SPNG_FMT_PNG, SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE),
             "start the image");
  // libspng takes rows in the PNG's own format: drop the A here, one row
  // at a time, from the top (GL row height-1).
  const size_t rgb_stride = static_cast<size_t>(width) * 3, rgba_stride = static_cast<size_t>(width) * 4;
  thread_local std::vector<std::uint8_t> row;  // reused by each encoding thread
  row.resize(rgb_stride);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba + static_cast<size_t>(height - 1 - y) * rgba_stride;
    std::uint8_t* dst = row.data();
    for (int x = 0; x < width; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
    const int rc = spng_encode_row(c, row.data(), rgb_stride);
    // The last row answers SPNG_EOI: the image is complete.
    if (rc != 0 && !(rc == SPNG_EOI && y == height - 1)) check_spng(rc, "encode a row");
  }
}

}  // namespace

void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out,
                const PngSettings& settings) {
  out.clear();
  if (settings.library == PngLibrary::Libspng) {
    encode_libspng(rgba_bottom_up, width, height, settings, out);
  } else {
    encode_libpng(rgba_bottom_up, width, height, settings, out);
  }
}

}  // namespace mm::render

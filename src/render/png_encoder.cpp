#include "render/png_encoder.hpp"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/run_deflate.hpp"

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

// ---- runs only (render/run_deflate.hpp) ----

void put_u32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

// A chunk whose type and data are already at p + 4 (type) and p + 8: its
// length in front and its CRC behind; returns the bytes it takes.
std::size_t close_chunk(std::uint8_t* p, std::size_t data_length) {
  put_u32(p, static_cast<std::uint32_t>(data_length));
  const auto crc = static_cast<std::uint32_t>(::crc32(0, p + 4, static_cast<uInt>(data_length + 4)));
  put_u32(p + 8 + data_length, crc);
  return data_length + 12;
}

void encode_runs(const std::uint8_t* rgba, int width, int height, std::vector<std::uint8_t>& out) {
  const size_t rgb_stride = static_cast<size_t>(width) * 3, rgba_stride = static_cast<size_t>(width) * 4;
  const size_t filtered = (rgb_stride + 1) * static_cast<size_t>(height);
  // Reused by each encoding thread; neither is cleared, both are written
  // before they are read.
  thread_local std::vector<std::uint8_t> file, line;
  const size_t most = 8 + 25 + 12 + RunDeflate::bound(filtered) + 12;
  if (file.size() < most) file.resize(most);
  // line: the last 3 bytes of the stream so far (copies reach back into
  // them), the filter byte, the filtered row.
  line.resize(3 + 1 + rgb_stride);

  std::uint8_t* p = file.data();
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  std::memcpy(p, kSignature, 8);
  std::uint8_t* chunk = p + 8;
  std::memcpy(chunk + 4, "IHDR", 4);
  put_u32(chunk + 8, static_cast<std::uint32_t>(width));
  put_u32(chunk + 12, static_cast<std::uint32_t>(height));
  chunk[16] = 8;                          // bits per sample
  chunk[17] = 2;                          // truecolour: RGB
  chunk[18] = chunk[19] = chunk[20] = 0;  // deflate, adaptive filters, not interlaced
  chunk += close_chunk(chunk, 13);

  std::memcpy(chunk + 4, "IDAT", 4);
  RunDeflate deflate(chunk + 8);
  std::uint8_t* const row = line.data() + 4;
  const std::uint8_t* above = nullptr;  // the GL row of the PNG row above
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba + static_cast<size_t>(height - 1 - y) * rgba_stride;  // PNG row y
    line[3] = 2;  // the Up filter: each byte minus the byte above
    if (above != nullptr && std::memcmp(src, above, rgba_stride) == 0) {
      deflate.add(line.data() + 3, 1);
      deflate.add_zeros(rgb_stride);
      line[0] = line[1] = line[2] = 0;
    } else {
      for (int x = 0; x < width; ++x) {
        const size_t i = static_cast<size_t>(x) * 4, o = static_cast<size_t>(x) * 3;
        for (size_t c = 0; c < 3; ++c) {
          row[o + c] = static_cast<std::uint8_t>(src[i + c] - (above != nullptr ? above[i + c] : 0));
        }
      }
      deflate.add(line.data() + 3, 1 + rgb_stride);
      std::memcpy(line.data(), row + rgb_stride - 3, 3);
    }
    above = src;
  }
  chunk += close_chunk(chunk, deflate.finish());

  std::memcpy(chunk + 4, "IEND", 4);
  chunk += close_chunk(chunk, 0);
  out.assign(file.data(), chunk);
}

}  // namespace

void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out,
                const PngSettings& settings) {
  out.clear();
  switch (settings.encoder) {
    case PngEncoder::Runs:
      encode_runs(rgba_bottom_up, width, height, out);
      break;
    case PngEncoder::Libpng:
      encode_libpng(rgba_bottom_up, width, height, settings, out);
      break;
  }
}

}  // namespace mm::render

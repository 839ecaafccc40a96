// PNG encoding of rendered frames, tuned for speed over size. Frames are
// flat-shaded: most rows equal the one above, which the Up filter turns
// into zeros, and the rest is mostly runs of flat colour. The frames'
// encoder (PngEncoder::Runs) codes just those runs (render/run_deflate.hpp)
// and skips a row equal to the one above with one compare; on a 1280x720
// frame it is about 4 times faster than libpng at level 1 with the Up
// filter, for files about 10% larger (docs/performance.md). zlib's Z_RLE
// strategy and libspng were no faster than that libpng baseline.
#pragma once

#include <cstdint>
#include <vector>

namespace mm::render {

// How a frame is encoded. Every choice writes the same pixels (PNG is
// lossless); they differ in speed and file size only. kFramePng is what the
// programs write; the others are kept for bench/render_bench.cpp, which
// measures them against each other on the same frame.
// Runs: the Up filter and runs only (render/run_deflate.hpp); level, filter
// and strategy apply to libpng only.
enum class PngEncoder { Libpng, Runs };
enum class PngFilter { None, Sub, Up, All };  // per row; All: the library's heuristic
enum class DeflateStrategy { Default, Rle, Filtered };

struct PngSettings {
  PngEncoder encoder = PngEncoder::Runs;
  int level = 1;  // zlib compression level, 0 .. 9
  PngFilter filter = PngFilter::Up;
  DeflateStrategy strategy = DeflateStrategy::Rle;
};

// What frames were written with before: libpng, level 1, Up, zlib's default
// strategy.
inline constexpr PngSettings kLibpngLevel1Up{PngEncoder::Libpng, 1, PngFilter::Up, DeflateStrategy::Default};
inline constexpr PngSettings kFramePng{};

// Encodes width x height RGBA pixels given bottom row first (GL order) as an
// 8-bit RGB PNG (frames are opaque), top row first as PNG wants. out is
// replaced and reuses its capacity. Throws std::runtime_error naming the
// library and its message on an encoder error.
void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out,
                const PngSettings& settings = kFramePng);

}  // namespace mm::render

// PNG encoding of rendered frames, tuned for speed over size. Frames are
// flat-shaded: most rows equal the one above, which the Up filter turns
// into zeros, and the runs of zeros and of flat colour are what deflate's
// run-length strategy (Z_RLE) finds without searching for longer matches.
#pragma once

#include <cstdint>
#include <vector>

namespace mm::render {

// How a frame is encoded. Every choice writes the same pixels (PNG is
// lossless); they differ in speed and file size only. kFramePng is what the
// programs write; the others are kept for bench/render_bench.cpp, which
// measures them against each other on the same frame.
enum class PngLibrary { Libpng, Libspng };
enum class PngFilter { None, Sub, Up, All };  // per row; All: the library's heuristic
enum class DeflateStrategy { Default, Rle, Filtered };

struct PngSettings {
  PngLibrary library = PngLibrary::Libspng;
  int level = 1;  // zlib compression level, 0 .. 9
  PngFilter filter = PngFilter::Up;
  DeflateStrategy strategy = DeflateStrategy::Rle;
};

// What frames were written with before: libpng, level 1, Up, zlib's default
// strategy.
inline constexpr PngSettings kLibpngLevel1Up{PngLibrary::Libpng, 1, PngFilter::Up, DeflateStrategy::Default};
inline constexpr PngSettings kFramePng{};

// Encodes width x height RGBA pixels given bottom row first (GL order) as an
// 8-bit RGB PNG (frames are opaque), top row first as PNG wants. out is
// replaced and reuses its capacity. Throws std::runtime_error naming the
// library and its message on an encoder error.
void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out,
                const PngSettings& settings = kFramePng);

}  // namespace mm::render

// PNG encoding of rendered frames, tuned for speed over size: zlib level 1
// and the Up filter (flat-shaded frames are mostly rows equal to the one
// above, which Up turns into zeros).
#pragma once

#include <cstdint>
#include <vector>

namespace mm::render {

// Encodes width x height RGBA pixels given bottom row first (GL order) as an
// 8-bit RGB PNG (frames are opaque), top row first as PNG wants. out is
// replaced and reuses its capacity. Throws std::runtime_error on a libpng
// error.
void encode_png(const std::uint8_t* rgba_bottom_up, int width, int height, std::vector<std::uint8_t>& out);

}  // namespace mm::render

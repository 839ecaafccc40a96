// Writes a frame read back from GL as an 8-bit RGB PNG file, atomically
// (a reader never sees half a file). zlib level 1 and the Up filter: the
// window's frames are mostly flat colour, and F12 or recording must not
// stall the window for long.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mm::app {

// rgba: width x height pixels, 4 bytes each, bottom row first (GL order).
// Throws IoError if the file cannot be written, std::runtime_error on a
// libpng error.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace mm::app

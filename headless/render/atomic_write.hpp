// Whole-file writes that appear under their final name only when complete:
// the bytes go to "<path>.tmp.<pid>" in the same directory, which is renamed
// over path. On any failure (disk full, no permission) the temporary is
// removed, nothing is left under path, and IoError names path.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mm::headless {

// Does not allocate: a frame a few milliseconds apart can call it freely.
void write_file_atomically(const char* path, const std::uint8_t* data, std::size_t size);

}  // namespace mm::headless

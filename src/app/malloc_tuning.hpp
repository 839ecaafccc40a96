// Keeps freed heap memory in the process instead of handing it back to the
// kernel. Every frame, Dear ImGui's GL3 backend re-specifies its vertex
// buffers (glBufferData) and Mesa's software rasteriser reallocates their
// storage; with glibc's defaults those blocks of a few hundred KB are
// unmapped or trimmed on free and page-faulted back in on the next frame.
// Measured under Xvfb + llvmpipe, 1280x720, panel with plots: ImGui's
// render went from about 8 ms to 1 ms per frame.
#pragma once

namespace mm::app {

// Call first thing in main, before any GL or SDL allocation.
void tune_malloc();

}  // namespace mm::app

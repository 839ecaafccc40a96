// A screen-space quad (shaders/text.vert): a glyph, or a solid rectangle
// when both uv corners are the atlas's white texel.
#pragma once

namespace mm::render {

struct QuadInstance {
  float rect[4];   // x0, y0, x1, y1 [px] from the top-left, y down
  float uv[4];     // u0, v0, u1, v1 in the font atlas
  float color[4];  // straight alpha
};
static_assert(sizeof(QuadInstance) == 12 * sizeof(float));

}  // namespace mm::render

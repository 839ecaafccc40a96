// Linear -> sRGB encoding, the CPU twin of linear_to_srgb() in the
// fragment shaders (for the clear colour).
#pragma once

#include <algorithm>
#include <cmath>

namespace mm::render {

inline float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace mm::render

// GLSL sources of shaders/, embedded at build time (cmake/render.cmake).
#pragma once

namespace mm {
extern const char kShapeVertSource[];
extern const char kShapeFragSource[];
extern const char kTextVertSource[];
extern const char kTextFragSource[];
}  // namespace mm

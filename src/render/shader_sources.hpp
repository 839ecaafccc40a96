// GLSL sources of shaders/, embedded at build time (src/render/CMakeLists.txt).
#pragma once

namespace mm {
extern const char kShapeVertSource[];
extern const char kShapeFragSource[];
extern const char kTextVertSource[];
extern const char kTextFragSource[];
extern const char kLineVertSource[];
extern const char kLineFragSource[];
}  // namespace mm

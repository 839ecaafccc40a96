// The colours of the picture. Scene colours are linear (scene.hpp), so the
// palette is written as the familiar sRGB hex codes and converted once.
//
// Modes use the mode table's colours (core/control/mode.hpp). A transition is drawn in the t colour
// for its whole 2 dtau^t (about 0.1 s), not blended between its two modes:
// a blend would read as "some other mode" for a few frames, while a flash
// of purple reads as "switching", which is what the overlay says too.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "core/control/mode.hpp"
#include "scene/scene.hpp"

namespace mm::scene {

// sRGB 0xRRGGBB -> linear Color with straight alpha a.
inline Color srgb(std::uint32_t hex, float a = 1.0f) {
  auto lin = [](std::uint32_t c8) {
    const double c = c8 / 255.0;
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  };
  return {lin((hex >> 16) & 0xff), lin((hex >> 8) & 0xff), lin(hex & 0xff), a};
}

inline Color with_alpha(Color c, float a) {
  c.a = a;
  return c;
}

namespace palette {

inline const Color grid_minor = srgb(0xDCDCDA);
inline const Color grid_major = srgb(0xBDBDBA);
inline const Color grid_axis = srgb(0x9A9A96);  // the world x and y axes

inline const Color ink = srgb(0x202020);           // text, joints, EE, scale bar
inline const Color ink_muted = srgb(0x707070);     // legend entries not current
inline const Color alarm = srgb(0xD62728);         // past a threshold, overlaps
inline const Color panel = srgb(0xFFFFFF, 0.78f);  // overlay background

inline const Color chassis = srgb(0x8C96A0);
inline const Color chassis_edge = srgb(0x3C4650);
inline const Color wheel = srgb(0x262626);
inline const Color heading = srgb(0xF5F5F5);

inline const Color limit_arc = srgb(0x404040, 0.6f);  // joint range
inline const Color needle = ink;

inline const Color target = srgb(0xD62728);
inline const Color path = srgb(0xD62728, 0.45f);
inline const Color trail = srgb(0x1F3A5F);  // alpha fades along the trail
inline const Color ghost = srgb(0x9A9A9A, 0.35f);
inline const Color ellipse_fill = srgb(0x0072B2, 0.12f);
inline const Color ellipse_edge = srgb(0x0072B2, 0.7f);

inline const Color wall = srgb(0x4A4A4A);
inline const Color wall_hit = alarm;
inline const Color prop = srgb(0x8B5A2B);
inline const Color prop_edge = srgb(0x5A3A1B);
inline const Color prop_touch = srgb(0xFFB000);  // touching the robot, or grabbed
inline const Color grab = srgb(0xFFB000, 0.8f);

}  // namespace palette

// The mode colours, from the mode table (core/control/mode.hpp), in its order.
inline const std::array<Color, kModeCount> kModeColors = [] {
  std::array<Color, kModeCount> c{};
  for (const ModeInfo& m : kModeTable) c[static_cast<std::size_t>(mode_index(m.mode))] = srgb(m.srgb);
  return c;
}();
inline const Color& mode_color(Mode m) { return kModeColors[static_cast<std::size_t>(mode_index(m))]; }

}  // namespace mm::scene

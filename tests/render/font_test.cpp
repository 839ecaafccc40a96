// The renderer's font (src/render/font.hpp): with DejaVu Sans Mono the
// atlas has the notation's glyphs at ProggyClean's advance; without the
// file it is ProggyClean, and the notation falls back to ASCII.
#include "render/font.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/label_writer.hpp"
#include "scene/notation.hpp"

namespace mm::render {
namespace {

TEST(Font, HasTheNotationsGlyphsFromDejaVu) {
  unsetenv("MMSIM_FONT_DIR");
  scene::set_notation(scene::Notation::Unicode);
  const Font font;
  ASSERT_EQ(scene::notation(), scene::Notation::Unicode) << "fonts-dejavu-core is a build dependency";
  for (unsigned cp : {0x3C1u /* ρ */, 0x3B5u /* ε */, 0x3B4u /* δ */, 0x394u /* Δ */, 0x1D49u /* ᵉ */, 0x1D50u /* ᵐ */,
                      0x1D56u /* ᵖ */, 0x1D57u /* ᵗ */, 0x1D9Cu /* ᶜ */, 0x2016u /* ‖ */, 0x207Au /* ⁺ */,
                      0x2713u /* ✓ */, 0x2717u /* ✗ */}) {
    EXPECT_TRUE(font.has_glyph(cp)) << std::hex << cp;
  }
  // Monospaced at 7 px per 13 px, as the scene sizes its boxes.
  EXPECT_EQ(font.text_width("εᵉ' 0.15", 13), 8 * 7.0f);
  EXPECT_EQ(font.text_width("‖J⁺‖", 26), 4 * 14.0f);
  EXPECT_FLOAT_EQ(font.text_width("abc", 13), scene::text_width_px(3, 13));
}

// The coverage [0, 255] that text drawn with its box's top-left at (0, 0)
// puts on each pixel of a w x h crop at 100% (each glyph texel lands on one
// pixel: src/render/font.hpp).
std::vector<int> crop(const Font& font, std::string_view text, float size, int w, int h) {
  std::vector<QuadInstance> quads;
  font.layout(text, size, 0, 0, {0, 0, 0, 1}, quads);
  std::vector<int> out(static_cast<size_t>(w * h), 0);
  for (const QuadInstance& q : quads) {
    const int x0 = static_cast<int>(q.rect[0]), y0 = static_cast<int>(q.rect[1]);
    const int u0 = static_cast<int>(q.uv[0] * static_cast<float>(font.atlas_width()) + 0.5f);
    const int v0 = static_cast<int>(q.uv[1] * static_cast<float>(font.atlas_height()) + 0.5f);
    for (int y = y0; y < static_cast<int>(q.rect[3]); ++y) {
      for (int x = x0; x < static_cast<int>(q.rect[2]); ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const int texel = font.atlas_pixels()[(v0 + y - y0) * font.atlas_width() + (u0 + x - x0)];
        out[static_cast<size_t>(y * w + x)] = std::max(out[static_cast<size_t>(y * w + x)], texel);
      }
    }
  }
  return out;
}

// The rows [first, last] of a crop w wide that hold ink (coverage >= 128).
std::pair<int, int> ink_rows(const std::vector<int>& c, int w) {
  int first = -1, last = -1;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 128) continue;
    const int row = static_cast<int>(i) / w;
    if (first < 0) first = row;
    last = row;
  }
  return {first, last};
}

TEST(Font, SuperscriptsAreReadableAndRaisedInSmallText) {
  unsetenv("MMSIM_FONT_DIR");
  scene::set_notation(scene::Notation::Unicode);
  const Font font;
  constexpr int w = 7, h = 13;  // one cell of 13 px text
  const std::pair<int, int> x_ink = ink_rows(crop(font, "x", 13, w, h), w);
  ASSERT_GE(x_ink.first, 0);
  for (std::string_view sup : {"ᵉ", "ᵐ", "ᵖ", "ᵗ", "ᶜ"}) {
    const std::pair<int, int> ink = ink_rows(crop(font, sup, 13, w, h), w);
    ASSERT_GE(ink.first, 0) << sup << " draws no ink at 13 px";
    // At least 4 px of solid ink (DejaVu's own is 3 px, with ᵉ and ᵐ alike)...
    EXPECT_GE(ink.second - ink.first + 1, 4) << sup;
    // ...and raised: it starts above a lower-case letter and ends above its foot.
    EXPECT_LT(ink.first, x_ink.first) << sup;
    EXPECT_LT(ink.second, x_ink.second) << sup;
  }
  // εᵉ' and εᵐ' differ in many pixels of their crops at 100%, not in one or two.
  const std::vector<int> e = crop(font, "εᵉ'", 13, 3 * w, h), m = crop(font, "εᵐ'", 13, 3 * w, h);
  int differ = 0;
  for (size_t i = 0; i < e.size(); ++i) differ += std::abs(e[i] - m[i]) >= 128 ? 1 : 0;
  EXPECT_GE(differ, 6);
}

TEST(Font, FallsBackToProggyCleanAndAsciiWithoutTheFile) {
  setenv("MMSIM_FONT_DIR", "/nonexistent-font-dir", 1);
  scene::set_notation(scene::Notation::Unicode);  // as if the file had been there when decided
  testing::internal::CaptureStderr();
  const Font font;
  const std::string err = testing::internal::GetCapturedStderr();
  unsetenv("MMSIM_FONT_DIR");
  EXPECT_EQ(scene::notation(), scene::Notation::Ascii);
  EXPECT_NE(err.find("/nonexistent-font-dir/DejaVuSansMono.ttf"), std::string::npos) << err;
  EXPECT_FALSE(font.has_glyph(0x3C1u));
  EXPECT_TRUE(font.has_glyph('A'));
  EXPECT_EQ(font.text_width("rho'", 13), 4 * 7.0f);
}

}  // namespace
}  // namespace mm::render

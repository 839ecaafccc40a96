// The renderer's font (src/render/font.hpp): with DejaVu Sans Mono the
// atlas has the notation's glyphs at ProggyClean's advance; without the
// file it is ProggyClean, and the notation falls back to ASCII.
#include "render/font.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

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

#include "render/font.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "scene/notation.hpp"

namespace mm::render {

namespace {

constexpr float kBaseSize = 13.0f;  // ProggyClean's design size [px], the smallest level

// Next code point of UTF-8 text; malformed bytes come out as '?'.
unsigned next_code_point(std::string_view text, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned b0 = byte(i++);
  if (b0 < 0x80) return b0;
  int extra = b0 >= 0xF0 ? 3 : b0 >= 0xE0 ? 2 : b0 >= 0xC0 ? 1 : -1;
  if (extra < 0) return '?';
  unsigned cp = b0 & (0x3Fu >> extra);
  for (; extra > 0; --extra) {
    if (i >= text.size() || (byte(i) & 0xC0) != 0x80) return '?';
    cp = (cp << 6) | (byte(i++) & 0x3F);
  }
  return cp;
}

const ImFontGlyph* glyph(const ImFont* font, unsigned cp) {
  // ImWchar is 16 bits in this build; FindGlyph falls back to '?'.
  return font->FindGlyph(static_cast<ImWchar>(cp <= 0xFFFF ? cp : '?'));
}

// Glyph ranges of text, and of ASCII and Latin-1 before it if asked: pairs
// of first and last code points, 0-terminated, that the atlas reads when
// it is built.
ImVector<ImWchar> ranges_of(std::string_view text, bool with_latin1) {
  ImFontGlyphRangesBuilder b;
  if (with_latin1) b.AddRanges(ImFontAtlas().GetGlyphRangesDefault());
  b.AddText(text.data(), text.data() + text.size());
  ImVector<ImWchar> out;
  b.BuildRanges(&out);
  return out;
}

// Built once, they live for the program.
const ImWchar* glyph_ranges() {
  static const ImVector<ImWchar> ranges = ranges_of(scene::notation_glyphs(), true);
  return ranges.Data;
}
const ImWchar* superscript_ranges() {
  static const ImVector<ImWchar> ranges = ranges_of(scene::notation_superscripts(), false);
  return ranges.Data;
}

// The superscripts are baked from the same font at kSuperscriptScale times
// the text's size and moved down by kSuperscriptDrop of it: DejaVu draws
// them about a third of the size high (a 3 px 'e' in 13 px text); so baked,
// ᵉ is about 5 px tall at 13 px, its top at the capitals' and its foot above
// the lower-case letters' middle, so that it still reads as raised.
constexpr float kSuperscriptScale = 1.4f;
constexpr float kSuperscriptDrop = 0.18f;

// The file's bytes in ImGui's allocator (the atlas owns and frees them);
// nullptr if it cannot be read.
void* read_font_file(const std::string& path, int& size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) return nullptr;
  size = static_cast<int>(bytes.size());
  void* data = ImGui::MemAlloc(bytes.size());
  std::copy(bytes.begin(), bytes.end(), static_cast<char*>(data));
  return data;
}

}  // namespace

ImFont* add_notation_font(ImFontAtlas& atlas, float size_px, bool mono) {
  ImFontConfig config;
  config.SizePixels = size_px;
  if (mono) {
    // Baked at the drawn size: no oversampling, whole-pixel advances, and
    // ProggyClean's advance (7 px per 13 px), the one the scene sizes the
    // boxes behind its text by (scene/label_writer.hpp); DejaVu Sans Mono's
    // own is 6.7 px at 13 px, each glyph is centred in the wider cell.
    config.OversampleH = config.OversampleV = 1;
    config.PixelSnapH = true;
    config.GlyphMinAdvanceX = config.GlyphMaxAdvanceX = std::round(size_px * 7.0f / 13.0f);
  }
  if (scene::unicode_notation()) {
    const std::string path = scene::font_file(mono);
    int size = 0;
    if (void* data = read_font_file(path, size)) {
      if (ImFont* f = atlas.AddFontFromMemoryTTF(data, size, size_px, &config, glyph_ranges())) {
        ImFontConfig sup = config;
        sup.MergeMode = true;
        sup.SizePixels = size_px * kSuperscriptScale;
        sup.GlyphOffset.y = std::round(size_px * kSuperscriptDrop);
        // The same bytes, owned (and freed) by the first input: both are
        // read when the atlas is built.
        sup.FontDataOwnedByAtlas = false;
        atlas.AddFontFromMemoryTTF(data, size, sup.SizePixels, &sup, superscript_ranges());
        return f;
      }
    }
    std::cerr << "note: font '" << path << "' did not load: symbols are drawn in ASCII (rho', eps_e')\n";
    scene::set_notation(scene::Notation::Ascii);
  }
  // ProggyClean is a pixel font: whatever the use, no oversampling.
  config.OversampleH = config.OversampleV = 1;
  config.PixelSnapH = true;
  return atlas.AddFontDefault(&config);
}

Font::Font() : atlas_(std::make_unique<ImFontAtlas>()) {
  for (int level = 0; level < kLevels; ++level) {
    fonts_[static_cast<size_t>(level)] = add_notation_font(*atlas_, kBaseSize * static_cast<float>(level + 1), true);
  }
  atlas_->GetTexDataAsAlpha8(&pixels_, &width_, &height_);
  if (pixels_ == nullptr || width_ <= 0 || height_ <= 0) {
    throw std::runtime_error("the built-in font atlas could not be built");
  }
  // The centre of the white texel, so that linear filtering stays white.
  white_u_ = atlas_->TexUvWhitePixel.x;
  white_v_ = atlas_->TexUvWhitePixel.y;
}

Font::~Font() = default;

bool Font::has_glyph(unsigned cp) const {
  return cp <= 0xFFFF && fonts_[0]->FindGlyphNoFallback(static_cast<ImWchar>(cp)) != nullptr;
}

const ImFont* Font::pick(float size) const {
  const int level = std::clamp(static_cast<int>(std::lround(size / kBaseSize)), 1, kLevels);
  return fonts_[static_cast<size_t>(level - 1)];
}

float Font::drawn_size(float size) const { return pick(size)->FontSize; }

float Font::text_width(std::string_view text, float size) const {
  const ImFont* font = pick(size);
  float widest = 0, x = 0;
  for (size_t i = 0; i < text.size();) {
    const unsigned cp = next_code_point(text, i);
    if (cp == '\n') {
      x = 0;
      continue;
    }
    if (cp == '\r') continue;
    x += glyph(font, cp)->AdvanceX;
    widest = std::max(widest, x);
  }
  return widest;
}

float Font::text_height(std::string_view text, float size) const {
  if (text.empty()) return 0;
  const float lines = 1.0f + static_cast<float>(std::count(text.begin(), text.end(), '\n'));
  return lines * line_height(size);
}

void Font::layout(std::string_view text, float size, float x, float y, const scene::Color& color,
                  std::vector<QuadInstance>& out) const {
  const ImFont* font = pick(size);
  // Whole pixels: the glyphs were baked at their drawn size, so each texel
  // lands on one pixel.
  const float x0 = std::round(x);
  float pen_x = x0, pen_y = std::round(y);
  for (size_t i = 0; i < text.size();) {
    const unsigned cp = next_code_point(text, i);
    if (cp == '\n') {
      pen_x = x0;
      pen_y += font->FontSize;
      continue;
    }
    if (cp == '\r') continue;
    const ImFontGlyph* g = glyph(font, cp);
    if (g->Visible) {
      out.push_back({{pen_x + g->X0, pen_y + g->Y0, pen_x + g->X1, pen_y + g->Y1},
                     {g->U0, g->V0, g->U1, g->V1},
                     {color.r, color.g, color.b, color.a}});
    }
    pen_x += g->AdvanceX;
  }
}

QuadInstance Font::solid(float x0, float y0, float x1, float y1, const scene::Color& c) const {
  return {{x0, y0, x1, y1}, {white_u_, white_v_, white_u_, white_v_}, {c.r, c.g, c.b, c.a}};
}

}  // namespace mm::render

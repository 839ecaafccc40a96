#include "render/font.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mm::render {

namespace {

constexpr float kBaseSize = 13.0f;  // ProggyClean's design size [px]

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

}  // namespace

Font::Font() : atlas_(std::make_unique<ImFontAtlas>()) {
  for (int level = 0; level < kLevels; ++level) {
    ImFontConfig config;
    config.SizePixels = kBaseSize * static_cast<float>(level + 1);
    // What AddFontDefault() sets without a template: a pixel font wants
    // no oversampling and whole-pixel advances.
    config.OversampleH = config.OversampleV = 1;
    config.PixelSnapH = true;
    fonts_[static_cast<size_t>(level)] = atlas_->AddFontDefault(&config);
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

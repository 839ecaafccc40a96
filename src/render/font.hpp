// The renderer's font: DejaVu Sans Mono (Debian's fonts-dejavu-core), with
// ASCII, Latin-1 and the glyphs of the notation (scene/notation.hpp), baked
// by ImFontAtlas into a coverage atlas. No ImGui context and no ImGui
// renderer are involved: the atlas is only the glyph source. Without the
// font file it is Dear ImGui's built-in ProggyClean (Latin-1 only), and the
// notation is ASCII.
//
// The font is baked at 13, 26 and 39 px (ProggyClean's design size and its
// multiples) and a label is drawn, unscaled and pixel-snapped, at the one
// nearest to its requested size (14 -> 13, 24 -> 26): never blurred by
// resampling. Characters the atlas lacks are drawn as '?'. The same file
// gives the same atlas, so frames stay deterministic.
#pragma once

#include <array>
#include <memory>
#include <string_view>
#include <vector>

#include "render/quad_instance.hpp"
#include "scene/scene.hpp"

struct ImFontAtlas;
struct ImFont;

namespace mm::render {

// Adds the notation's font at size_px [px] to atlas: for the panel (mono =
// false: DejaVu Sans, ImGui's default oversampling) or for the renderer's
// text (mono = true: DejaVu Sans Mono, no oversampling, whole-pixel
// advances). In the ASCII notation, or when the file does not load (the
// notation then falls back to ASCII), it is ProggyClean. Never nullptr.
ImFont* add_notation_font(ImFontAtlas& atlas, float size_px, bool mono);

class Font {
 public:
  Font();
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Coverage, one byte per texel, rows top to bottom.
  const unsigned char* atlas_pixels() const { return pixels_; }
  int atlas_width() const { return width_; }
  int atlas_height() const { return height_; }

  // The atlas has the glyph of code point cp (else it is drawn as '?').
  bool has_glyph(unsigned cp) const;

  // The size [px] text of the requested size is drawn at.
  float drawn_size(float size) const;
  // Extent [px] of text (lines separated by '\n') at the requested size.
  float line_height(float size) const { return drawn_size(size); }
  float text_width(std::string_view text, float size) const;
  float text_height(std::string_view text, float size) const;

  // Appends one quad per visible glyph, the text's box having its top-left
  // corner at (x, y) [px].
  void layout(std::string_view text, float size, float x, float y, const scene::Color& color,
              std::vector<QuadInstance>& out) const;
  // A solid rectangle [px] through the atlas's white texel.
  QuadInstance solid(float x0, float y0, float x1, float y1, const scene::Color& color) const;

 private:
  static constexpr int kLevels = 3;  // 13, 26, 39 px
  const ImFont* pick(float size) const;

  std::unique_ptr<ImFontAtlas> atlas_;
  std::array<ImFont*, kLevels> fonts_{};
  unsigned char* pixels_ = nullptr;  // owned by atlas_
  int width_ = 0, height_ = 0;
  float white_u_ = 0, white_v_ = 0;
};

}  // namespace mm::render

// Appends labels to a Scene while reusing last frame's Label slots and
// their strings' capacity, so a steady-state frame allocates nothing (a
// cleared vector<Label> would free every string longer than the small
// buffer and allocate it again).
#pragma once

#include <cstddef>
#include <string_view>

#include "scene/scene.hpp"

namespace mm::scene {

// Advance of the renderer's font [px per character at size 1], used only
// to size the translucent panels behind text: both of its monospaced
// fonts (render/font.hpp) advance 7 px at 13 px, 14 at 26 and 21 at 39.
inline constexpr float kCharWidth = 7.0f / 13.0f;
// Text sizes [px]: the font is drawn unscaled at 13, 26 or 39.
inline constexpr float kTextSize = 13.0f;
inline float text_width_px(std::size_t chars, float size) { return kCharWidth * size * chars; }
// Characters (code points) of UTF-8 text: each is one advance wide.
inline std::size_t char_count(std::string_view text) {
  std::size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

class LabelWriter {
 public:
  explicit LabelWriter(Scene& scene) : labels_(scene.labels) {}

  Label& add(std::string_view text, P2 at, bool screen, float size, const Color& color) {
    if (n_ == labels_.size()) labels_.emplace_back();
    Label& l = labels_[n_++];
    l.text.assign(text);
    l.at = at;
    l.screen = screen;
    l.size = size;
    l.color = color;
    return l;
  }
  // Drops the slots this frame did not use. Call once, after the last add.
  void finish() { labels_.resize(n_); }

 private:
  std::vector<Label>& labels_;
  std::size_t n_ = 0;
};

}  // namespace mm::scene

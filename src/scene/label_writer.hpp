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
// to size the translucent panels behind text: the built-in pixel font
// (ProggyClean) advances 7 px at its 13 px design size.
inline constexpr float kCharWidth = 7.0f / 13.0f;
// Text sizes [px]: the pixel font is drawn crisp, unscaled, at 13, 26 or 39.
inline constexpr float kTextSize = 13.0f;
inline float text_width_px(std::size_t chars, float size) { return kCharWidth * size * chars; }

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

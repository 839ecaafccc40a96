// Where the panel draws some of its fields, for end-to-end tests that click
// on them: each --print-item KEY prints "mmsim: item KEY at X0 Y0 X1 Y1" in
// window points once the panel has drawn it, and again whenever it moves
// (a rejected edit's rule, shown under its field, moves the fields below),
// so the last such line is where the field is now. Keys go in the order
// given. The panel notes each editor's rectangle under its key
// (ui::PanelModel::item_rects, ui/panel.cpp); nothing is clicked, focused
// or edited.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ui/panel.hpp"

namespace mm::app {

class ItemProbe {
 public:
  explicit ItemProbe(std::vector<std::string> keys);
  // For PanelModel::item_rects before the panel is drawn; null without keys.
  ui::ItemRects* rects();
  // After the panel is drawn: prints each key that is new or has moved,
  // once "mmsim: item KEY not found in the panel" for a key not drawn in
  // its first few frames, and "mmsim: item KEY gone" when a key that was
  // drawn no longer is (a refusal cleared, a section closed).
  void after_panel();

 private:
  struct Key {
    std::string name;
    bool printed = false;  // found, or said not found
    bool shown = false;    // drawn in the last frame
    ui::ItemRect last;     // as last printed
  };
  std::vector<Key> keys_;
  ui::ItemRects rects_;
  int frames_ = 0;
};

}  // namespace mm::app

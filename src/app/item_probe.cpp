#include "app/item_probe.hpp"

#include <cstdio>

namespace mm::app {

namespace {

// A key the panel has not drawn after this many frames is said not found
// (a collapsed section, a misspelt key); it is printed should it appear later.
constexpr int kFramesToFind = 5;

}  // namespace

ItemProbe::ItemProbe(std::vector<std::string> keys) {
  for (std::string& k : keys) {
    Key key;
    key.name = std::move(k);
    keys_.push_back(std::move(key));
  }
}

ui::ItemRects* ItemProbe::rects() {
  if (keys_.empty()) return nullptr;
  rects_.clear();
  return &rects_;
}

void ItemProbe::after_panel() {
  if (keys_.empty()) return;
  ++frames_;
  for (Key& k : keys_) {
    const auto at = rects_.find(k.name);
    if (at != rects_.end() && !(k.printed && k.shown && k.last == at->second)) {
      const ui::ItemRect& r = at->second;
      std::printf("mmsim: item %s at %.1f %.1f %.1f %.1f\n", k.name.c_str(), r.x0, r.y0, r.x1, r.y1);
      k.printed = true;
      k.last = r;
    } else if (at == rects_.end() && k.shown) {
      std::printf("mmsim: item %s gone\n", k.name.c_str());
    } else if (at == rects_.end() && !k.printed && frames_ >= kFramesToFind) {
      std::printf("mmsim: item %s not found in the panel\n", k.name.c_str());
      k.printed = true;
    }
    k.shown = at != rects_.end();
  }
  std::fflush(stdout);
}

}  // namespace mm::app

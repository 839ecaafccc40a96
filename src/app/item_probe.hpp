// Where the panel draws one of its parameter fields, for end-to-end tests
// that click on it (--print-item KEY prints "mmsim: item KEY at X0 Y0 X1 Y1"
// in window points once the panel is up). The panel gives each field the
// ImGui ID of "##v" under PushID(KEY) (ui/panel.cpp); the probe points
// ImGui's navigation at that ID for one frame, reads back the rectangle
// ImGui records for the navigated item, then clears the navigation.
// Nothing is clicked or edited.
#pragma once

#include <string>

namespace mm::app {

class ItemProbe {
 public:
  explicit ItemProbe(std::string key) : key_(std::move(key)) {}
  // Call after NewFrame, before the panel is drawn.
  void before_panel();
  // Call after the panel is drawn; prints once when found, or gives up
  // after a few frames with a line saying so.
  void after_panel();
  bool done() const { return done_; }

 private:
  std::string key_;
  bool armed_ = false, done_ = false;
  int tries_ = 0;
  unsigned id_ = 0;
};

}  // namespace mm::app

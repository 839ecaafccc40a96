// Where the panel draws some of its parameter fields, for end-to-end tests
// that click on them (each --print-item KEY prints "mmsim: item KEY at X0 Y0
// X1 Y1" in window points once the panel is up; one key per frame, in the
// order given). The panel gives each field the
// ImGui ID of "##v" under PushID(KEY) (ui/panel.cpp); the probe points
// ImGui's navigation at that ID for one frame, reads back the rectangle
// ImGui records for the navigated item, then clears the navigation.
// Nothing is clicked or edited.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mm::app {

class ItemProbe {
 public:
  explicit ItemProbe(std::vector<std::string> keys) : keys_(std::move(keys)), done_(keys_.empty()) {}
  // Call after NewFrame, before the panel is drawn.
  void before_panel();
  // Call after the panel is drawn; prints the current key once found, or
  // gives up on it after a few frames with a line saying so, then goes on
  // to the next.
  void after_panel();
  bool done() const { return done_; }

 private:
  std::vector<std::string> keys_;
  std::size_t next_ = 0;  // the key being probed
  bool armed_ = false, done_ = false;
  int tries_ = 0;
  unsigned id_ = 0;
};

}  // namespace mm::app

// --echo-input: a line on stdout for every input the window has taken, so a
// scripted test waits for each input's acknowledgement instead of sleeping a
// fixed time and hoping (tests/app/xvfb_lib.sh, act). Lines are printed once
// the frame that took the input has been drawn, so its effect is on screen
// and an input sent after the line reaches a later frame:
//   mmsim: input key N | key ctrl+A | text 3 | wheel 1 | button 1 down | button 1 up
//   mmsim: input motion X Y      (window points)
//   mmsim: input drop            (a file dropped on the window)
//   mmsim: status TEXT           (the panel's status line changed, e.g. a screenshot saved)
//   mmsim: readout T; NAME = V   (the plot read-out under the pointer changed)
#pragma once

#include <SDL.h>

#include <string>

namespace mm::app {

// The echo line of one SDL event without its "mmsim: input " prefix; empty
// for events that are not inputs (window, focus, key releases, ...).
std::string describe_input(const SDL_Event& event);

class InputEcho {
 public:
  explicit InputEcho(bool enabled) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  // One polled event, after the window has handled it.
  void event(const SDL_Event& event);
  // The panel's status line as of this frame; echoed when it changes.
  void status(const std::string& text);
  // The panel's plot read-out as of this frame (its lines joined by "; ");
  // echoed when it changes to another non-empty text.
  void readout(const std::string& text);
  // After the frame is swapped: prints what this frame took, and flushes.
  void flush();

 private:
  bool enabled_;
  std::string pending_;
  std::string last_status_;
  std::string last_readout_;
};

}  // namespace mm::app

// The modal "Overwrite FILE?" of the panel's Save: Yes writes, No keeps
// the file. Enter answers Yes and Esc No. While it is open, ImGui takes the
// keyboard and the mouse, so no key reaches the scene.
#pragma once

#include <string>

namespace mm::app {

class OverwriteDialog {
 public:
  enum class Answer { None, Yes, No };

  // Opens the dialog for path on the next draw().
  void ask(std::string path);
  // Call once per frame, between NewFrame and Render. Returns the answer
  // in the frame it is given (the dialog then closes), else None.
  Answer draw();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool open_next_ = false;
};

}  // namespace mm::app

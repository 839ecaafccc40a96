// Text broken into lines at spaces only. Dear ImGui's TextWrapped (1.86)
// may also break after '.', ',' or ';', which splits a number such as
// 0.128385 across two lines ("0." and "128385"); the panel's conditions
// and rejected edits are full of numbers, so it wraps them with this.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mm::ui {

// The lines of text, each at most width wide as measure() gives it [px],
// broken at spaces (and at '\n'). A word wider than width stands alone on
// its line, unbroken.
std::vector<std::string> wrap_at_spaces(std::string_view text, float width,
                                        const std::function<float(std::string_view)>& measure);

}  // namespace mm::ui

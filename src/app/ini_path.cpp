#include "app/ini_path.hpp"

#include "app/xdg_dir.hpp"

namespace mm::app {

std::string imgui_ini_path() {
  const std::string dir = xdg_mmsim_dir("XDG_CONFIG_HOME", ".config");
  return dir.empty() ? dir : dir + "/imgui.ini";
}

}  // namespace mm::app

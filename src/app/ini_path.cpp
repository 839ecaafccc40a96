#include "app/ini_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace mm::app {

std::string imgui_ini_path() {
  namespace fs = std::filesystem;
  fs::path base;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && xdg[0] == '/') {
    base = xdg;  // the spec ignores relative values
  } else if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0') {
    base = fs::path(home) / ".config";
  } else {
    return {};
  }
  const fs::path dir = base / "mmsim";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) return {};
  return (dir / "imgui.ini").string();
}

}  // namespace mm::app

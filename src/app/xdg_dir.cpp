#include "app/xdg_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace mm::app {

std::string xdg_mmsim_dir(const char* variable, const char* home_fallback) {
  namespace fs = std::filesystem;
  fs::path base;
  if (const char* xdg = std::getenv(variable); xdg != nullptr && xdg[0] == '/') {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0') {
    base = fs::path(home) / home_fallback;
  } else {
    return {};
  }
  const fs::path dir = base / "mmsim";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) return {};
  return dir.string();
}

}  // namespace mm::app

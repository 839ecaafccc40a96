// mmsim's folder under an XDG base directory: $VARIABLE/mmsim when VARIABLE
// holds an absolute path (the spec ignores relative ones), else
// ~/HOME_FALLBACK/mmsim. Created if needed; "" when neither can be had, and
// then what would live there is simply not kept. The panel layout goes
// under XDG_CONFIG_HOME (app/ini_path.hpp), the session files under
// XDG_STATE_HOME (app/session_file.hpp).
#pragma once

#include <string>

namespace mm::app {

std::string xdg_mmsim_dir(const char* variable, const char* home_fallback);

}  // namespace mm::app

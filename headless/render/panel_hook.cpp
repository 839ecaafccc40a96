#include "headless/render/panel_hook.hpp"

namespace mm::cli {

// No panel is built in yet. To plug one in, return its draw call here, e.g.
//   return ui::headless_panel(sim);
// and link its library into mmsim-headless.
PanelHook make_panel_hook(const Simulation& /*sim*/) { return {}; }

}  // namespace mm::cli

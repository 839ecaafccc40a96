// The discrete state sigma of the switched controller (Fig. 3).
#pragma once

#include <cstdint>

namespace mm {

enum class Mode : std::uint8_t { E, M, P, T };

// The one table of the modes, read by the trace, frames.json, the scene,
// the overlay's legend, the plots and the panel's badge. Colours are the
// Okabe-Ito colour-blind-safe set (e blue, m orange, p bluish green, t
// reddish purple) as sRGB hex; the scene converts them to linear once
// (scene/palette.hpp), ImGui takes them as they are.
struct ModeInfo {
  Mode mode;
  char letter;         // the trace's and the overlay's name: 'e'
  const char* name;    // "end-effector task"
  const char* legend;  // the legend's line: "e  end-effector task"
  std::uint32_t srgb;  // 0xRRGGBB
};

inline constexpr int kModeCount = 4;
inline constexpr ModeInfo kModeTable[kModeCount] = {
    {Mode::E, 'e', "end-effector task", "e  end-effector task", 0x0072B2},
    {Mode::M, 'm', "arm reconfigures", "m  arm reconfigures", 0xE69F00},
    {Mode::P, 'p', "platform turns", "p  platform turns", 0x009E73},
    {Mode::T, 't', "transition", "t  transition", 0xCC79A7},
};

// The table is indexed by Mode: a mode's row, its plot level (bottom to
// top e, m, p, t) and its slot in per-mode counts are this index.
inline constexpr int mode_index(Mode m) { return static_cast<int>(m) & 3; }
inline const ModeInfo& mode_info(Mode m) { return kModeTable[mode_index(m)]; }
constexpr bool mode_table_in_order() {
  for (int i = 0; i < kModeCount; ++i) {
    if (mode_index(kModeTable[i].mode) != i) return false;
  }
  return true;
}
static_assert(mode_table_in_order(), "kModeTable is indexed by Mode");
inline char mode_char(Mode m) { return mode_info(m).letter; }

// Where the controller is in its switching sequence.
struct ModeState {
  Mode mode = Mode::E;
  Mode from = Mode::E;  // mode before the current transition (== mode outside t)
  Mode to = Mode::E;    // mode after the current transition (== mode outside t)
  int t_step = 0;       // steps since t began (valid in t)
  double p_dir = 1.0;   // sign of u_w in p, chosen at m -> t -> p (docs/controller.md, "Where mmsim departs": p's
                        // turning direction)
  double p_exit = 0.0;  // |align| that ends p [m], reachable for ||f|| (docs/controller.md, "Folded arms and p")
};

// The allowed sequences e->t->m, m->t->e, m->t->p, p->t->m.
inline bool transition_allowed(Mode from, Mode to) {
  return (from == Mode::E && to == Mode::M) || (from == Mode::M && to == Mode::E) ||
         (from == Mode::M && to == Mode::P) || (from == Mode::P && to == Mode::M);
}

}  // namespace mm

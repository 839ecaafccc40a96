// The discrete state sigma of the switched controller (Fig. 3).
#pragma once

#include <cstdint>

namespace mm {

enum class Mode : std::uint8_t { E, M, P, T };

inline char mode_char(Mode m) {
  switch (m) {
    case Mode::E: return 'e';
    case Mode::M: return 'm';
    case Mode::P: return 'p';
    case Mode::T: return 't';
  }
  return '?';
}

// Where the controller is in its switching sequence.
struct ModeState {
  Mode mode = Mode::E;
  Mode from = Mode::E;   // mode before the current transition (== mode outside t)
  Mode to = Mode::E;     // mode after the current transition (== mode outside t)
  int t_step = 0;        // steps since t began (valid in t)
  double p_dir = 1.0;    // sign of u_w in p, chosen at m -> t -> p (docs/controller.md, "Where mmsim departs": p's turning direction)
  double p_exit = 0.0;   // |align| that ends p [m], reachable for ||f|| (docs/controller.md, "Folded arms and p")
};

// The allowed sequences e->t->m, m->t->e, m->t->p, p->t->m.
inline bool transition_allowed(Mode from, Mode to) {
  return (from == Mode::E && to == Mode::M) || (from == Mode::M && to == Mode::E) ||
         (from == Mode::M && to == Mode::P) || (from == Mode::P && to == Mode::M);
}

}  // namespace mm

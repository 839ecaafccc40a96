// A caller's own desired EE velocity for the e law (docs/controller.md,
// "Your own e law"): it takes the place of v_ff + k_e (p_ref - p_e) in
// (13) and of nothing else. The e law still saturates it to v_e_max, solves
// (9) with J^+, applies the input bounds (8) and the e-law guard, and the
// switching, m, p and t stay as they are, so the guarantees do not depend
// on what the hook returns (a finite length-2 velocity).
//
// A plain function and a context pointer: unset (fn == nullptr), it costs
// the e law one branch; set, a call per evaluation and no allocation.
#pragma once

#include "core/model/kinematics.hpp"
#include "core/path/reference.hpp"

namespace mm {

struct EDesiredQuery {
  double t;               // time of the state [s] (a step's midpoint; at a reset, the time itself)
  const State& state;     // the state the e law is evaluated at
  const Kinematics& kin;  // its kinematics; sigma_min_sq and d_feas may be NaN (Scope::Laws)
  const RefSample& ref;   // the reference there
};

struct EDesiredHook {
  // Returns the desired EE velocity [m/s]; may throw, and the step that
  // called it is then lost (the caller resets the simulation).
  Vec2 (*fn)(void* context, const EDesiredQuery& query) = nullptr;
  void* context = nullptr;
};

}  // namespace mm

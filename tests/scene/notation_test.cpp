// The core's ASCII spellings of the paper's symbols in free text, drawn in
// the Unicode notation, and left alone where they are part of a name.
#include "scene/notation.hpp"

#include <gtest/gtest.h>

namespace mm::scene {
namespace {

TEST(InNotation, WritesTheCoresSpellingsAsTheirGlyphs) {
  set_notation(Notation::Unicode);
  EXPECT_EQ(in_notation("||J+|| <= rho holds in e. Must exceed rho'."), "‖J⁺‖ ≤ ρ holds in e. Must exceed ρ'.");
  EXPECT_EQ(in_notation("d(q*, F^c) > eps^e'"), "d(q*, Fᶜ) > εᵉ'");
  EXPECT_EQ(in_notation("between eps_m and delta_p; eps_m' >= eps_m"), "between εᵐ and δᵖ; εᵐ' ≥ εᵐ");
  EXPECT_EQ(in_notation("delta^m' + (dtau^t/2 + dt) v_q"), "δᵐ' + (Δτᵗ/2 + dt) v_q");
  EXPECT_EQ(in_notation("(rho, eps_e')"), "(ρ, εᵉ')");
  // The conditions' norms: ||J^+(q*)||, ||f(q*)||, ||U_q||.
  EXPECT_EQ(in_notation("||J^+(q*)|| < rho'"), "‖J⁺(q*)‖ < ρ'");
  EXPECT_EQ(in_notation("delta^p < ||f(q*)||; L_J ||U_q||"), "δᵖ < ‖f(q*)‖; L_J ‖U_q‖");
}

TEST(InNotation, LeavesNamesAndTheAsciiNotationAlone) {
  set_notation(Notation::Unicode);
  // Keys and longer words keep their letters.
  EXPECT_EQ(in_notation("controller.rho_switch = 4"), "controller.rho_switch = 4");
  EXPECT_EQ(in_notation("key 'controller.eps_e_switch'"), "key 'controller.eps_e_switch'");
  EXPECT_EQ(in_notation("rhombus epsilon dtau_total"), "rhombus epsilon dtau_total");
  EXPECT_EQ(in_notation("sigma_min(q*) - L_J"), "sigma_min(q*) - L_J");
  set_notation(Notation::Ascii);
  EXPECT_EQ(in_notation("||J+|| <= rho'"), "||J+|| <= rho'");
  set_notation(Notation::Unicode);
}

}  // namespace
}  // namespace mm::scene

// The tooltip of every parameter's editor (src/ui/panel.hpp, param_tooltip):
// the symbol in the panel's notation, the key, what it does with its
// equation, and the section of docs/controller.md that explains it.
#include <gtest/gtest.h>

#include <string>

#include "core/spec/param_table.hpp"
#include "scene/notation.hpp"
#include "ui/panel.hpp"

namespace mm::ui {
namespace {

TEST(ParamTooltip, EveryControllerRowNamesItsSymbolKeyAndSection) {
  int rows = 0;
  for (const ParamInfo& row : param_table()) {
    if (row.section != "controller") continue;
    ++rows;
    const std::string tip = param_tooltip(row);
    EXPECT_FALSE(row.doc.empty()) << row.key() << " names no section of docs/controller.md";
    std::string key = "(";  // appended: GCC 12 warns (-Wrestrict) at "(" + string
    key += row.key() + ")";
    std::string see = "See docs/controller.md, \"";
    see += row.doc;
    see += "\".";
    EXPECT_NE(tip.find(key), std::string::npos) << tip;
    EXPECT_NE(tip.find(see), std::string::npos) << tip;
    if (row.type != ParamType::Flag) {
      EXPECT_EQ(tip.rfind(scene::param_symbol(row), 0), 0u) << tip;  // the symbol first
    }
    if (!row.unit.empty()) {
      std::string unit = "[";
      unit += row.unit;
      unit += "]";
      EXPECT_NE(tip.find(unit), std::string::npos) << tip;
    }
  }
  EXPECT_GE(rows, 17);
}

TEST(ParamTooltip, TheSwitchingThresholdsSayTheirEquationInTheNotation) {
  scene::set_notation(scene::Notation::Unicode);
  EXPECT_EQ(param_tooltip(*find_param("controller.rho_switch")),
            "ρ'  (controller.rho_switch)\nSwitch (12): e hands to m when ‖J⁺‖ reaches ρ' (or is predicted to reach "
            "ρ).\nSee docs/controller.md, \"Switching\".");
  scene::set_notation(scene::Notation::Ascii);  // without the font: the table's ASCII label
  EXPECT_EQ(param_tooltip(*find_param("controller.eps_e_switch")).rfind("eps_e'  (controller.eps_e_switch)\n", 0), 0u);
  EXPECT_NE(param_tooltip(*find_param("controller.delta_p")).find("(21)"), std::string::npos);
  EXPECT_NE(param_tooltip(*find_param("controller.delta_m_switch")).find("(16)"), std::string::npos);
}

}  // namespace
}  // namespace mm::ui

// The paper's symbols as drawn text, in one notation for the panel, the
// overlay, the plots and the docs: Unicode (ρ', εᵉ', δᵐ', ‖J⁺‖, d(q, Fᶜ)),
// whose glyphs the DejaVu fonts of Debian's fonts-dejavu-core have. When
// the font file cannot be read, text is drawn with Dear ImGui's built-in
// ProggyClean (ASCII only) and the same symbols are written in ASCII
// (rho', eps_e', ||J+||), the parameter table's `label` column.
#pragma once

#include <string>
#include <string_view>

#include "core/spec/param_table.hpp"

namespace mm::scene {

enum class Notation { Unicode, Ascii };

// Decided on first use: Unicode if the proportional and the monospaced
// font files can both be read; otherwise Ascii, with one note on stderr.
Notation notation();
// Tests pin it; a font loader that could not use the file falls back.
void set_notation(Notation n);
inline bool unicode_notation() { return notation() == Notation::Unicode; }

// The font files: DejaVuSans.ttf (the panel) and DejaVuSansMono.ttf (the
// renderer's text, monospaced because the scene sizes the boxes behind its
// text by character count). $MMSIM_FONT_DIR replaces their directory,
// /usr/share/fonts/truetype/dejavu, and else set_font_dir's folder.
std::string font_file(bool mono);
// A program's own font folder (the Python package's), for this process
// only; set once at start, before any font is loaded. "" for none.
void set_font_dir(const std::string& dir);

// Every character beyond Latin-1 that drawn text uses, as UTF-8, but the
// superscripts: the glyph ranges a font atlas bakes besides ASCII and
// Latin-1.
std::string_view notation_glyphs();
// The superscript letters and signs (ᵉ ᵐ ᵖ ᵗ ᶜ ᵃ ⁺ ⁻). A font draws them at
// about a third of its size, 3 px tall in 13 px text, where εᵉ' and εᵐ'
// cannot be told apart; the atlas bakes them larger (render/font.cpp).
std::string_view notation_superscripts();

// The table writes a superscript letter as ^x (ε^e'); drawn text and the
// docs use the superscript glyph (εᵉ'). Other text is left as it is.
std::string superscripted(std::string_view symbol);

// Free text from the core (a parameter's meaning, a condition's rule, a
// rejected edit's message) in the current notation. The core spells the
// symbols in ASCII (rho', eps^e', eps_e', delta^m', dtau^t, ||J+||, F^c,
// <=): in the Unicode notation each becomes its glyphs (ρ', εᵉ', δᵐ', Δτᵗ,
// ‖J⁺‖, Fᶜ, ≤). A spelling that is part of a longer name (rho_switch,
// controller.eps_e) is left alone; so is all text in the ASCII notation.
std::string in_notation(std::string_view text);

// A parameter's symbol in the current notation: superscripted(symbol), or
// its ASCII label.
std::string param_symbol(const ParamInfo& row);

// Symbols that are not parameters of the table, in the current notation.
enum class Sym {
  Jpinv,      // ‖J⁺‖, ||J+||
  DFeas,      // d(q, Fᶜ), d(q,F^c)
  PlusMinus,  // ±, +-
};
const char* sym(Sym s);
// The symbol of a [controller] key, e.g. "rho_switch" -> ρ' or rho'.
std::string key_symbol(std::string_view name);

}  // namespace mm::scene

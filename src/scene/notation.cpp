#include "scene/notation.hpp"

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>

namespace mm::scene {

namespace {

// -1: not decided yet.
std::atomic<int> g_notation{-1};
std::once_flag g_decided;

bool readable(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c;
  return in.good() && in.read(&c, 1).good();
}

void decide() {
  for (bool mono : {false, true}) {
    const std::string path = font_file(mono);
    if (!readable(path)) {
      std::cerr << "note: font '" << path
                << "' cannot be read (Debian package fonts-dejavu-core): symbols are drawn in ASCII (rho', "
                   "eps_e')\n";
      g_notation.store(static_cast<int>(Notation::Ascii));
      return;
    }
  }
  g_notation.store(static_cast<int>(Notation::Unicode));
}

}  // namespace

Notation notation() {
  if (g_notation.load() < 0) {
    std::call_once(g_decided, [] {
      if (g_notation.load() < 0) decide();
    });
  }
  return static_cast<Notation>(g_notation.load());
}

void set_notation(Notation n) { g_notation.store(static_cast<int>(n)); }

std::string& own_font_dir() {
  static std::string dir;
  return dir;
}

void set_font_dir(const std::string& dir) { own_font_dir() = dir; }

std::string font_file(bool mono) {
  const char* dir = std::getenv("MMSIM_FONT_DIR");
  const std::string base = dir && *dir               ? std::string(dir)
                           : !own_font_dir().empty() ? own_font_dir()
                                                     : std::string("/usr/share/fonts/truetype/dejavu");
  return base + (mono ? "/DejaVuSansMono.ttf" : "/DejaVuSans.ttf");
}

std::string_view notation_glyphs() {
  // Greek of the paper, ‖ − ≤ ≥ → ← ↺ ✓ ✗ and ·.
  return "αβγδεζηθικλμνξοπρστυφχψωΔΣΩ ‖−≤≥→←↺✓✗·";
}

std::string_view notation_superscripts() { return "ᵉᵐᵖᵗᶜᵃ⁺⁻"; }

std::string superscripted(std::string_view symbol) {
  std::string out;
  for (std::size_t i = 0; i < symbol.size(); ++i) {
    if (symbol[i] == '^' && i + 1 < symbol.size()) {
      const char* sup = nullptr;
      switch (symbol[i + 1]) {
        case 'e':
          sup = "ᵉ";
          break;
        case 'm':
          sup = "ᵐ";
          break;
        case 'p':
          sup = "ᵖ";
          break;
        case 't':
          sup = "ᵗ";
          break;
        case 'c':
          sup = "ᶜ";
          break;
        default:
          break;
      }
      if (sup) {
        out += sup;
        ++i;
        continue;
      }
    }
    out += symbol[i];
  }
  return out;
}

namespace {

// The ASCII spellings of the core's text and their glyphs, longest first
// where one begins another (eps_e' before eps_e).
struct Spelling {
  std::string_view ascii, glyphs;
};
constexpr Spelling kSpellings[] = {
    {"||J+||", "‖J⁺‖"}, {"||", "‖"},       {"J^+", "J⁺"},       {"F^c", "Fᶜ"},       {"eps^e'", "εᵉ'"},
    {"eps_e'", "εᵉ'"},  {"eps^e", "εᵉ"},   {"eps_e", "εᵉ"},     {"eps^m'", "εᵐ'"},   {"eps_m'", "εᵐ'"},
    {"eps^m", "εᵐ"},    {"eps_m", "εᵐ"},   {"delta^m'", "δᵐ'"}, {"delta_m'", "δᵐ'"}, {"delta^p", "δᵖ"},
    {"delta_p", "δᵖ"},  {"dtau^t", "Δτᵗ"}, {"dtau_t", "Δτᵗ"},   {"rho'", "ρ'"},      {"rho", "ρ"},
    {"<=", "≤"},        {">=", "≥"},
};

// Part of a name: a key (controller.rho_switch) or a longer word (rhos).
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

}  // namespace

std::string in_notation(std::string_view text) {
  if (!unicode_notation()) return std::string(text);
  std::string out;
  out.reserve(text.size() + 16);
  std::size_t i = 0;
  while (i < text.size()) {
    bool replaced = false;
    // A name only at the start of a word, so that a key's tail is never
    // read as a symbol; an operator (||, <=) anywhere.
    const bool word_start = i == 0 || !name_char(text[i - 1]);
    for (const Spelling& s : kSpellings) {
      if (!word_start && name_char(s.ascii.front())) continue;
      if (text.substr(i, s.ascii.size()) != s.ascii) continue;
      const std::size_t end = i + s.ascii.size();
      const bool word = std::isalnum(static_cast<unsigned char>(s.ascii.back())) || s.ascii.back() == '\'';
      if (word && end < text.size() && (name_char(text[end]) && text[end] != '.')) continue;
      out += s.glyphs;
      i = end;
      replaced = true;
      break;
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

std::string param_symbol(const ParamInfo& row) {
  return unicode_notation() ? superscripted(row.symbol) : std::string(row.label);
}

const char* sym(Sym s) {
  const bool u = unicode_notation();
  switch (s) {
    case Sym::Jpinv:
      return u ? "‖J⁺‖" : "||J+||";
    case Sym::DFeas:
      return u ? "d(q, Fᶜ)" : "d(q,F^c)";
    case Sym::PlusMinus:
      return u ? "±" : "+-";
  }
  return "";
}

std::string key_symbol(std::string_view name) {
  for (const ParamInfo& row : param_table()) {
    if (row.section == "controller" && row.name == name) return param_symbol(row);
  }
  return std::string(name);
}

}  // namespace mm::scene

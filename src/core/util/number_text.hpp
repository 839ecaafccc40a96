// The one number formatter of the project. Every file, message and table
// writes its numbers through it, in one of four styles:
//   Shortest   the shortest text that reads back as the same double
//              (messages, frames.json);
//   TomlFloat  the same, with ".0" added where it would read back as an
//              integer (scenario files, --vary values: TOML keeps the type);
//   Digits10   10 significant digits, as printf's %.10g (traces, sweep CSV);
//   Digits6    6 significant digits, as %g (numbers for people to read).
// NaN and infinities are "nan", "inf" and "-inf" in every style, as TOML
// spells them.
#pragma once

#include <cstddef>
#include <string>

namespace mm {

enum class NumberStyle { Shortest, TomlFloat, Digits10, Digits6 };

// Writes v into buf (no terminating NUL) and returns the length: no
// allocation, for the trace writers' rows.
std::size_t write_number(char (&buf)[32], double v, NumberStyle style);

std::string number_text(double v, NumberStyle style = NumberStyle::Shortest);

}  // namespace mm

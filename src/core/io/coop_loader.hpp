// Cooperative scenario files -> RunSpec with a transport. A file is
// cooperative when it has a top-level [[robots]] array; each entry holds the
// robot keys of a single scenario ([platform], [[joints]], [constraints],
// [controller]), read by the same readers, plus its grasp point. --set
// reaches them as robots.I.KEY (0-based I). Throws InputError naming file,
// key, value, rule. Front ends load through run_loader.hpp, which takes
// either kind of file.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/spec/run_spec.hpp"

namespace mm::coop_io {

// doc: the parsed file with the overrides applied. LoadFor::Sweep leaves out
// the start rule (each EE on its grasp point at t = 0): the sweep places the
// robots there itself (study/sample_draw.hpp).
RunSpec load_coop_document(const toml::table& doc, const std::string& source, const std::vector<Override>& overrides,
                           LoadFor load_for = LoadFor::Run);

}  // namespace mm::coop_io

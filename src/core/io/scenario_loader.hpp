// TOML scenario files -> Scenario, with every rule checked. Throws
// InputError naming file, line, key, value and rule on bad input.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

// "controller.rho=6" style overrides, applied to the parsed document before
// validation so that they obey exactly the same rules as the file.
struct Override {
  std::string key;    // dotted path; array elements by 0-based index: joints.1.min
  std::string value;  // TOML value text: 6, -1.5, true, "circle", [1, 2]
};

// Parses "KEY=VALUE"; throws InputError on a malformed argument.
Override parse_override(std::string_view arg);

// Whether the load ends with the chattering rule's dry run
// (sim/interval_budget.hpp). A sweep skips it: it draws q0 and the target
// per sample after the load, and applies the rule to each sample's own run.
enum class DryRun { Check, Skip };

// text: TOML document; source: name used in messages (a path or "<built-in paper_3r>").
Scenario load_scenario_text(std::string_view text, const std::string& source,
                            const std::vector<Override>& overrides = {}, DryRun dry_run = DryRun::Check);
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {},
                            DryRun dry_run = DryRun::Check);

// The key a failed condition is reported against: the override (--set)
// that sets one of the keys the rule reads, if any (the last such), else
// the condition's own key.
std::string reported_key(const Condition& c, const std::vector<Override>& overrides);

// "FILE (with --set A=1 --set B=2)": where a rule that no one key breaks
// (the chattering rule) was broken; just FILE without overrides.
std::string source_with_sets(const std::string& source, const std::vector<Override>& overrides);

// The compiled-in text of assets/scenarios/paper_3r.toml.
std::string_view default_scenario_text();
// The file a CLI scenario argument names; "" for the built-in default. A
// bare name (no '/', no ".toml") is looked up among the scenarios first
// ($MMSIM_SCENARIO_DIR, then an installed prefix's share/mmsim/scenarios
// next to the executable, then assets/scenarios of the source tree for
// executables in its build tree: docs/library.md), then taken as a file in
// the working directory; anything else is a path.
// Throws InputError for a directory, or a name that matches nothing.
std::string resolve_scenario_path(const std::string& arg);
// Every name a bare scenario argument finds (the scenarios' directories
// above, and the built-in paper_3r), sorted: the window's scenario picker.
std::vector<std::string> scenario_names();
// Resolves a CLI scenario argument: an existing path, or a name in
// assets/scenarios/ ("paper_3r"). Empty -> the built-in default.
Scenario load_scenario_arg(const std::string& arg, const std::vector<Override>& overrides = {},
                           DryRun dry_run = DryRun::Check);

}  // namespace mm

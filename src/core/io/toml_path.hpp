// Dotted scenario keys ("controller.rho", "joints.1.min": array elements by
// 0-based index) and their lookup in a parsed TOML document.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mm::scenario_io {

// Splits at '.'; empty components are kept so that callers can reject them.
std::vector<std::string> split_key(std::string_view dotted);

// "3" -> 3; anything but decimal digits -> nullopt.
std::optional<std::size_t> parse_index(std::string_view component);

// The node at dotted or, when it is absent, its deepest existing ancestor
// other than the root; nullptr when there is neither. Used to point messages
// about defaulted keys at the table they would go in.
const toml::node* find_nearest(const toml::table& root, std::string_view dotted);
// The node at dotted; nullptr when the document does not give it.
const toml::node* find_exact(const toml::table& root, std::string_view dotted);

}  // namespace mm::scenario_io

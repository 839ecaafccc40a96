// Dotted scenario keys ("controller.rho", "joints.1.min") and their lookup in
// a parsed TOML document. Array elements go by index: the joints count from
// 1, as q1 .. qn do (joints.1 is the first joint, joints.3.max is q3's);
// every other array (robots, path points, rows of A) counts from 0.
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

// Whether the array at dotted path array_path counts its elements from 1 in
// keys: the per-joint arrays ("joints", "robots.0.joints",
// "controller.u_q_max"), as q1 .. qn do.
bool counts_from_one(std::string_view array_path);
// The 0-based element that component names in the array at array_path;
// nullopt when it names none (not an index, or 0 where counting from 1).
std::optional<std::size_t> element_index(std::string_view array_path, std::string_view component);
// The key component that names element i (0-based) of the array at array_path.
std::string element_key(std::string_view array_path, std::size_t i);

// The node at dotted or, when it is absent, its deepest existing ancestor
// other than the root; nullptr when there is neither. Used to point messages
// about defaulted keys at the table they would go in.
const toml::node* find_nearest(const toml::table& root, std::string_view dotted);
// The node at dotted; nullptr when the document does not give it.
const toml::node* find_exact(const toml::table& root, std::string_view dotted);

}  // namespace mm::scenario_io

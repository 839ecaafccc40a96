// "Did you mean ...?" for misspelt keys.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mm {

// Edit distance counting insertions, deletions, substitutions and swaps of
// adjacent characters (the commonest typo) as one edit each.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to key, if it is close enough to be a plausible typo
// of it; ties go to the earlier candidate.
std::optional<std::string> closest_key(std::string_view key, std::span<const std::string_view> candidates);

}  // namespace mm

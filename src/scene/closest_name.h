// "Did you mean ...?" for misspelt keys and choices.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace scene {

// Levenshtein distance (insertions, deletions, substitutions, each cost 1).
int edit_distance(std::string_view a, std::string_view b);

// The candidate closest to name, or "" when none is close enough to be a plausible typo
// (distance at most max(2, length / 3)).
std::string closest_name(std::string_view name, std::span<const std::string> candidates);

}  // namespace scene

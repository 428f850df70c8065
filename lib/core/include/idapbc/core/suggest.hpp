// "Did you mean ...?": the closest candidate by edit distance.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace idapbc {

// Levenshtein distance (insertions, deletions, substitutions).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough
// (distance at most max(1, |word|/3), and case-insensitive equality wins).
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace idapbc

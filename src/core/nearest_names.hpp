// The names nearest a misspelt one, for "did you mean" in error messages.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// Levenshtein distance (insertions, deletions, substitutions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Up to `most` of `candidates` nearest `given` (case-insensitive; a candidate that starts
/// with `given` counts as near), nearest first; only those within a third of the name's
/// length (at least 2 edits), so that unrelated names are not offered.
std::vector<std::string> nearest_names(std::string_view given, const std::vector<std::string>& candidates,
                                       std::size_t most = 3);

}  // namespace strata

// "Did you mean ...?" suggestions for misspelt keys and choices.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotordyn::io {

/// Optimal-string-alignment (restricted Damerau-Levenshtein) distance: insertions,
/// deletions, substitutions and transpositions of adjacent characters each cost 1
/// (Damerau 1964; Boytsov 2011, "Indexing methods for approximate dictionary searching").
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, when it is close enough to be a likely misspelling:
/// equal ignoring case, or at most max(1, round-up(|word| / 3)) edits away (and fewer edits than
/// |word|). Ties go to the earlier candidate.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace rotordyn::io

#pragma once
// "Did you mean" for misspelled keys and plugin names.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace infosched {

// Edit distance (insertions, deletions, substitutions; case-insensitive).
int edit_distance(std::string_view a, std::string_view b);

// The closest of `candidates` to `word` if it is close enough to be a likely
// misspelling (distance <= max(1, size/3), or `word` is a prefix of it),
// else empty.
std::string closest_match(std::string_view word, std::span<const std::string> candidates);

// "a, b, c".
std::string join(std::span<const std::string> items, std::string_view separator = ", ");

}  // namespace infosched

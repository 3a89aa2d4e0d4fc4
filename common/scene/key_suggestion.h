// "Did you mean" for scene files: a misspelt key or method name should be answered with the
// name the user most likely meant, not only with "unknown".
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace isotrace {

// Optimal-string-alignment distance: insertions, deletions, substitutions and transpositions of
// neighbours each count 1, so "stpe" is one edit from "step" (the commonest typing slip).
int edit_distance(std::string_view a, std::string_view b);

// The known name closest to `word` when it is close enough to be a likely typo (at most 2
// edits, ignoring case, and at most half the letters of the longer word); empty otherwise.
std::string closest_name(std::string_view word, const std::vector<std::string>& known);

// " (did you mean 'step'?)" or "" — ready to append to a message.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& known);

// "a, b, c" for messages that list what is allowed.
std::string join_names(const std::vector<std::string>& names);

}  // namespace isotrace

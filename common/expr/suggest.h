// "did you mean" for unknown names. Internal to the parser.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace isotrace::expr {

// " (did you mean 'sin'?)" when a known name (x y z, pi, a parameter, a function) is within a
// small edit distance of `name`, else "".
std::string suggestion(std::string_view name, const std::vector<std::string>& params,
                       bool functions_first);

}  // namespace isotrace::expr

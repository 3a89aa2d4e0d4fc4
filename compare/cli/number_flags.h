// The checks of numeric options (--step, --tolerance, --steps, --scale, --frames, --warmup),
// in place of CLI11's Range, PositiveNumber and NonNegativeNumber: those let NaN through (every
// comparison with it is false, so "nan" is neither below the minimum nor above the maximum)
// and print their bounds with std::to_string, DBL_MAX as 309 digits. Here a number must be
// finite and all of the text must be the number; a refusal says what was expected and shows
// the bounds as common/text/number_text.h writes them.
#pragma once

#include <CLI/CLI.hpp>

namespace isotrace {

// A finite number greater than 0.
CLI::Validator positive_number();
// A finite number in [lo, hi].
CLI::Validator number_between(double lo, double hi);
// A whole number of at least `lowest` (that fits an int).
CLI::Validator whole_number_from(int lowest);

}  // namespace isotrace

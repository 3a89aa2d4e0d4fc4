// Numbers as a person writes them, for every message and for `isotrace check`: the shortest
// digits that read back as the same double, in plain notation where that is short (10, 0.5,
// 1920, 33554432) and in scientific notation otherwise, with no '+' and no padded exponent
// (1e-5, 2.5e-7, 1.7976931348623157e308). printf's %g gives "1e+01" for 10 at one digit and
// std::to_string gives DBL_MAX as 309 digits; neither is how anyone writes a number.
#pragma once

#include <string>

namespace isotrace {

// "nan", "inf" and "-inf" for the non-finite values; "-0" keeps the sign of a negative zero,
// so that the text always reads back as the same value (the expression printer relies on it).
std::string number_text(double value);

}  // namespace isotrace

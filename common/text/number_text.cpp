#include "common/text/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace isotrace {
namespace {

// Plain notation for exponents in [kLowestPlain, 0) and for larger numbers up to kMaxPadding
// zeros after the significant digits: 0.0001 and 1000000 are read at a glance, 0.00001 and
// 10000000 are counted, and 1e-5 and 1e7 are what people in numerics write for those.
constexpr int kLowestPlain = -4;
constexpr int kMaxPadding = 6;

}  // namespace

std::string number_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // The shortest %.*e that reads back exactly: 1 to 17 significant digits.
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  // buf is "[-]d[.ddd]e[+-]xx": split it into sign, significant digits and exponent.
  const std::string_view text(buf);
  const std::size_t e = text.find('e');
  const bool negative = text[0] == '-';
  std::string significand;
  for (char c : text.substr(negative ? 1 : 0, e - (negative ? 1 : 0)))
    if (c != '.') significand += c;
  const int exponent = std::atoi(buf + e + 1);  // of the first digit: d.ddd x 10^exponent
  const int count = int(significand.size());

  // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "." + std::string.
  std::string out = negative ? "-" : "";
  if (exponent >= kLowestPlain && exponent < 0) {
    out += "0.";
    out.append(std::size_t(-exponent - 1), '0');
    out += significand;
  } else if (exponent >= 0 && exponent + 1 - count <= kMaxPadding) {
    if (exponent + 1 >= count) {
      out += significand;
      out.append(std::size_t(exponent + 1 - count), '0');
    } else {
      out.append(significand, 0, std::size_t(exponent + 1));
      out += '.';
      out.append(significand, std::size_t(exponent + 1));
    }
  } else {
    out += significand[0];
    if (count > 1) {
      out += '.';
      out.append(significand, 1);
    }
    out += 'e';
    out += std::to_string(exponent);
  }
  return out;
}

}  // namespace isotrace

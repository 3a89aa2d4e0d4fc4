// pow(x, y) with std::pow's domain: a negative base only with an integer exponent.
// (The simplifier expands integer literal exponents to products; pow reaches here for real
// exponents, parameters, and exponents that are expressions.)
#include <cmath>

#include "common/interval/interval_ops.h"
#include "common/interval/piecewise.h"

namespace isotrace::interval {

using detail::add_libm;

namespace {

bool is_integer(double v) {
  return std::isfinite(v) && v == std::floor(v);
}

// x^n for an integer n != 0 on a piece that does not contain 0 (or n > 0): monotone between
// the ends on each side of 0, so the extremes are end values, plus 0 for an even n > 0 over 0.
void integer_power(Interval x, double n, PieceCollector& out) {
  const double a = std::pow(x.lo, n), b = std::pow(x.hi, n);
  const bool even = std::fmod(n, 2.0) == 0.0;
  if (n > 0.0) {
    if (even && x.lo < 0.0 && x.hi > 0.0) return out.add(0.0, up(std::max(a, b), kLibmUlps));
    return add_libm(out, std::min(a, b), std::max(a, b));
  }
  if (x.lo > 0.0 || x.hi < 0.0) return add_libm(out, std::min(a, b), std::max(a, b));
  // n < 0 and 0 in x: a pole at 0, undefined there; each side runs off to infinity.
  out.mark_undefined();
  out.mark_discontinuous();
  if (x.lo < 0.0) {  // [x.lo, 0): x^n from a out to -inf (odd n) or +inf (even n)
    if (even)
      out.add(down(a, kLibmUlps), kInf);
    else
      out.add(-kInf, up(a, kLibmUlps));
  }
  if (x.hi > 0.0) out.add(down(b, kLibmUlps), kInf);  // (0, x.hi]
}

// x^y over a box with x >= 0: monotone in each variable, so the extremes are at the corners
// (with the limits 0^y and x^(+-inf) that std::pow gives there).
Interval corner_range(Interval x, Interval y) {
  const double c[4] = {std::pow(x.lo, y.lo), std::pow(x.lo, y.hi), std::pow(x.hi, y.lo),
                       std::pow(x.hi, y.hi)};
  Interval r{kInf, -kInf};
  for (double v : c) {
    if (v != v) return {0.0, kInf};
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

void pow_piece(Interval x, Interval y, PieceCollector& out) {
  if (y.is_point() && is_integer(y.lo)) {
    if (y.lo == 0.0) return out.add(1.0, 1.0);  // std::pow(x, 0) is 1 for every x
    return integer_power(x, y.lo, out);
  }
  // Base below 0 with a non-integer exponent: outside the domain.
  if (x.lo < 0.0) {
    out.mark_undefined();
    out.mark_discontinuous();
    // With an interval exponent some exponents in it may be integers, where a negative base is
    // defined and gives +-|x|^y; enclose those values by their magnitude.
    if (!y.is_point() && std::floor(y.hi) >= std::ceil(y.lo)) {
      const Interval mag = corner_range({std::max(0.0, -x.hi), -x.lo}, y);
      add_libm(out, -mag.hi, mag.hi);
    }
  }
  if (x.hi < 0.0) return;
  const Interval base{std::max(x.lo, 0.0), x.hi};
  // 0^y is 0 for y > 0, 1 for y = 0 and a pole for y < 0: a jump, and undefined below 0.
  if (base.lo == 0.0 && y.lo <= 0.0) {
    out.mark_discontinuous();
    if (y.lo < 0.0) out.mark_undefined();
  }
  const Interval r = corner_range(base, y);
  out.add(std::max(0.0, down(r.lo, kLibmUlps)), up(r.hi, kLibmUlps));
}

}  // namespace

IntervalValue pow(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, pow_piece);
}

}  // namespace isotrace::interval

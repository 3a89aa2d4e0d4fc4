// exp log sqrt abs min max floor sign.
#include <cmath>

#include "common/interval/directed.h"
#include "common/interval/interval_ops.h"
#include "common/interval/piecewise.h"

namespace isotrace::interval {

using detail::add_libm;

namespace {

// fmin / fmax: where one operand is NaN the result is the other one, so an undefined operand
// lets the other operand's values through, and the result is undefined only where both are.
template <class Bound>
IntervalValue min_max(const IntervalValue& a, const IntervalValue& b, Bound bound) {
  PieceCollector out;
  for (int i = 0; i < a.count(); ++i)
    for (int j = 0; j < b.count(); ++j) {
      const Interval x = a.piece(i), y = b.piece(j);
      out.add(bound(x.lo, y.lo), bound(x.hi, y.hi));  // exact: picks one of the bounds
    }
  if (a.maybe_undefined())
    for (int j = 0; j < b.count(); ++j) out.add(b.piece(j));
  if (b.maybe_undefined())
    for (int i = 0; i < a.count(); ++i) out.add(a.piece(i));
  if (a.maybe_undefined() && b.maybe_undefined()) out.mark_undefined();
  // Switching between "the other operand" and "the smaller one" at a domain edge can jump.
  if (a.maybe_discontinuous() || b.maybe_discontinuous() || a.maybe_undefined() ||
      b.maybe_undefined())
    out.mark_discontinuous();
  return out.finish();
}

}  // namespace

IntervalValue exp(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    out.add(std::max(0.0, down(std::exp(x.lo), kLibmUlps)), up(std::exp(x.hi), kLibmUlps));
  });
}

IntervalValue log(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (x.lo <= 0.0) out.mark_undefined();  // log(0) is a pole, not a value
    if (x.hi <= 0.0) return;
    add_libm(out, std::log(std::max(x.lo, 0.0)), std::log(x.hi));
  });
}

IntervalValue sqrt(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (x.lo < 0.0) out.mark_undefined();
    if (x.hi < 0.0) return;
    // Directed (exact roots stay exact: sqrt(4) is 2, sqrt(0) is 0); never below 0.
    out.add(std::max(0.0, sqrt_down(std::max(x.lo, 0.0))), sqrt_up(x.hi));
  });
}

IntervalValue abs(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (x.lo >= 0.0) return out.add(x);
    if (x.hi <= 0.0) return out.add(-x.hi, -x.lo);
    out.add(0.0, std::max(-x.lo, x.hi));
  });
}

IntervalValue min(const IntervalValue& a, const IntervalValue& b) {
  return min_max(a, b, [](double x, double y) { return std::min(x, y); });
}

IntervalValue max(const IntervalValue& a, const IntervalValue& b) {
  return min_max(a, b, [](double x, double y) { return std::max(x, y); });
}

IntervalValue floor(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    const double lo = std::floor(x.lo), hi = std::floor(x.hi);  // exact
    if (lo == hi) return out.add(lo, lo);
    out.mark_discontinuous();
    if (hi == lo + 1.0) {  // one jump: two values, and nothing between them
      out.add(lo, lo);
      return out.add(hi, hi);
    }
    out.add(lo, hi);
  });
}

IntervalValue sign(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (x.hi < 0.0) return out.add(-1.0, -1.0);
    if (x.lo > 0.0) return out.add(1.0, 1.0);
    if (x.lo == 0.0 && x.hi == 0.0) return out.add(0.0, 0.0);
    out.mark_discontinuous();
    if (x.lo < 0.0) out.add(-1.0, -1.0);
    out.add(0.0, 0.0);
    if (x.hi > 0.0) out.add(1.0, 1.0);
  });
}

}  // namespace isotrace::interval

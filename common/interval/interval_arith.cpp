// + - * / and unary minus.
#include <cmath>

#include "common/interval/interval_ops.h"
#include "common/interval/piecewise.h"

namespace isotrace::interval {

using detail::add_rounded;

namespace {

// A bound of a product. 0 * inf is taken as 0: an infinite bound only says "unbounded", and a
// real number times exactly 0 is 0.
double bound_product(double x, double y) { return (x == 0.0 || y == 0.0) ? 0.0 : x * y; }

void mul_piece(Interval a, Interval b, PieceCollector& out) {
  const double p1 = bound_product(a.lo, b.lo), p2 = bound_product(a.lo, b.hi);
  const double p3 = bound_product(a.hi, b.lo), p4 = bound_product(a.hi, b.hi);
  add_rounded(out, std::min(std::min(p1, p2), std::min(p3, p4)),
              std::max(std::max(p1, p2), std::max(p3, p4)));
}

void square_piece(Interval a, PieceCollector& out) {
  const double l2 = bound_product(a.lo, a.lo), h2 = bound_product(a.hi, a.hi);
  if (a.lo >= 0.0) return add_rounded(out, l2, h2);
  if (a.hi <= 0.0) return add_rounded(out, h2, l2);
  out.add(0.0, up(std::max(l2, h2), kArithmeticUlps));  // a square is never below 0
}

void div_piece(Interval a, Interval b, PieceCollector& out) {
  if (b.lo > 0.0 || b.hi < 0.0) {
    const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    double lo = kInf, hi = -kInf;
    for (double v : q) {
      // inf / inf: both operands already unbounded; nothing tighter is known.
      if (v != v) return out.add(Interval::entire());
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return add_rounded(out, lo, hi);
  }
  // The denominator may be 0: undefined there, and the quotient jumps across it.
  out.mark_undefined();
  out.mark_discontinuous();
  if (b.lo == 0.0 && b.hi == 0.0) return;  // x / 0 everywhere: no value at all
  if (a.contains(0.0)) return out.add(Interval::entire());
  // a is of one sign; the quotient runs off to infinity on each side of b = 0.
  const double near = a.lo > 0.0 ? a.lo : a.hi;  // the end of a nearest to 0
  const bool positive = a.lo > 0.0;
  if (b.hi > 0.0) {  // b in (0, b.hi]: near / b.hi, then out to +-inf
    const double q = near / b.hi;
    if (positive)
      out.add(down(q, kArithmeticUlps), kInf);
    else
      out.add(-kInf, up(q, kArithmeticUlps));
  }
  if (b.lo < 0.0) {  // b in [b.lo, 0)
    const double q = near / b.lo;
    if (positive)
      out.add(-kInf, up(q, kArithmeticUlps));
    else
      out.add(down(q, kArithmeticUlps), kInf);
  }
}

}  // namespace

IntervalValue add(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, [](Interval x, Interval y, PieceCollector& out) {
    add_rounded(out, x.lo + y.lo, x.hi + y.hi);
  });
}

IntervalValue sub(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, [](Interval x, Interval y, PieceCollector& out) {
    add_rounded(out, x.lo - y.hi, x.hi - y.lo);
  });
}

IntervalValue mul(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, mul_piece);
}

IntervalValue square(const IntervalValue& a) {
  // Piece by piece: both factors are the same point, so no cross product of pieces arises.
  return detail::unary(a, square_piece);
}

IntervalValue div(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, div_piece);
}

IntervalValue neg(const IntervalValue& a) {
  // Exact: negation only flips the sign bit.
  return detail::unary(a, [](Interval x, PieceCollector& out) { out.add(-x.hi, -x.lo); });
}

}  // namespace isotrace::interval

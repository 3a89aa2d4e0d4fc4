// + - * / and unary minus, with directed rounding (directed.h): exact results stay exact.
#include <cmath>

#include "common/interval/directed.h"
#include "common/interval/interval_ops.h"
#include "common/interval/piecewise.h"

namespace isotrace::interval {

namespace {

// The corners of a product or quotient, each rounded both ways; the lower bound is the least
// of the rounded-down corners and the upper the greatest of the rounded-up ones (taking the
// least corner first and rounding it afterwards would be wrong where two corners tie after
// rounding but not before).
template <class Corner>
void corner_range(double a0, double a1, double b0, double b1, Corner corner, PieceCollector& out) {
  const Rounded c[4] = {corner(a0, b0), corner(a0, b1), corner(a1, b0), corner(a1, b1)};
  double lo = c[0].down, hi = c[0].up;
  for (const Rounded& r : c) {
    lo = std::min(lo, r.down);
    hi = std::max(hi, r.up);
  }
  out.add(lo, hi);
}

void mul_piece(Interval a, Interval b, PieceCollector& out) {
  corner_range(a.lo, a.hi, b.lo, b.hi, mul_rounded, out);
}

void square_piece(Interval a, PieceCollector& out) {
  if (a.lo >= 0.0) return out.add(mul_down(a.lo, a.lo), mul_up(a.hi, a.hi));
  if (a.hi <= 0.0) return out.add(mul_down(a.hi, a.hi), mul_up(a.lo, a.lo));
  out.add(0.0, std::max(mul_up(a.lo, a.lo), mul_up(a.hi, a.hi)));  // never below 0
}

void div_piece(Interval a, Interval b, PieceCollector& out) {
  if (b.lo > 0.0 || b.hi < 0.0) {
    for (double x : {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi})
      if (x != x) return out.add(Interval::entire());  // inf / inf: nothing tighter is known
    return corner_range(a.lo, a.hi, b.lo, b.hi, div_rounded, out);
  }
  // The denominator may be 0: undefined there, and the quotient jumps across it.
  out.mark_undefined();
  out.mark_discontinuous();
  if (b.lo == 0.0 && b.hi == 0.0) return;  // x / 0 everywhere: no value at all
  if (a.contains(0.0)) return out.add(Interval::entire());
  // a is of one sign; the quotient runs off to infinity on each side of b = 0.
  const bool positive = a.lo > 0.0;
  const double near = positive ? a.lo : a.hi;  // the end of a nearest to 0
  if (b.hi > 0.0) {                            // b in (0, b.hi]: near / b.hi, then out to +-inf
    if (positive)
      out.add(div_down(near, b.hi), kInf);
    else
      out.add(-kInf, div_up(near, b.hi));
  }
  if (b.lo < 0.0) {  // b in [b.lo, 0)
    if (positive)
      out.add(-kInf, div_up(near, b.lo));
    else
      out.add(div_down(near, b.lo), kInf);
  }
}

}  // namespace

IntervalValue add(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, [](Interval x, Interval y, PieceCollector& out) {
    out.add(add_down(x.lo, y.lo), add_up(x.hi, y.hi));
  });
}

IntervalValue sub(const IntervalValue& a, const IntervalValue& b) {
  return detail::binary(a, b, [](Interval x, Interval y, PieceCollector& out) {
    out.add(sub_down(x.lo, y.hi), sub_up(x.hi, y.lo));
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

// How an operation on single intervals lifts to IntervalValues: applied to every piece (every
// pair of pieces for a binary op), the operands' flags carried over, the results merged.
// Private to common/interval/.
#pragma once

#include "common/interval/interval.h"
#include "common/interval/rounding.h"

namespace isotrace::interval::detail {

template <class PieceOp>
IntervalValue unary(const IntervalValue& a, PieceOp op) {
  PieceCollector out;
  out.inherit(a);
  for (int i = 0; i < a.count(); ++i) op(a.piece(i), out);
  return out.finish();
}

template <class PieceOp>
IntervalValue binary(const IntervalValue& a, const IntervalValue& b, PieceOp op) {
  PieceCollector out;
  out.inherit(a);
  out.inherit(b);
  for (int i = 0; i < a.count(); ++i)
    for (int j = 0; j < b.count(); ++j) op(a.piece(i), b.piece(j), out);
  return out.finish();
}

// [lo, hi] computed by libm, widened outward by the assumed libm error (rounding.h).
inline void add_libm(PieceCollector& out, double lo, double hi) {
  out.add(down(lo, kLibmUlps), up(hi, kLibmUlps));
}

}  // namespace isotrace::interval::detail

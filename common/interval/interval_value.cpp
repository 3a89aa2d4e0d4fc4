#include "common/interval/interval.h"

namespace isotrace::interval {

bool IntervalValue::may_contain(double v) const {
  for (int k = 0; k < count_; ++k)
    if (piece_[k].contains(v)) return true;
  return false;
}

int IntervalValue::certain_sign() const {
  if (maybe_undefined()) return 0;
  if (certainly_positive()) return 1;
  if (certainly_negative()) return -1;
  return 0;
}

Interval IntervalValue::hull() const {
  if (count_ == 0) return Interval::entire();
  return {piece_[0].lo, piece_[count_ - 1].hi};
}

void PieceCollector::add(double lo, double hi) {
  // A NaN bound comes from inf - inf or 0 * inf in a bound formula, i.e. from bounds that had
  // already overflowed: "unbounded" is the only enclosure that is still true.
  if (lo != lo) lo = -kInf;
  if (hi != hi) hi = kInf;
  if (hi < lo) std::swap(lo, hi);
  if (n_ == kCapacity) {  // cannot happen with two-piece operands; stay safe if it does
    pieces_[n_ - 1] = interval::hull(pieces_[n_ - 1], {lo, hi});
    return;
  }
  pieces_[n_++] = {lo, hi};
}

IntervalValue PieceCollector::finish() {
  IntervalValue out;
  out.maybe_undefined_ = undefined_;
  out.maybe_discontinuous_ = discontinuous_;
  if (n_ == 0) return out;
  if (n_ == 1) {  // the common case: no sorting, no merging
    out.piece_[0] = pieces_[0];
    out.count_ = 1;
    return out;
  }
  std::sort(pieces_, pieces_ + n_, [](Interval a, Interval b) { return a.lo < b.lo; });
  int m = 0;  // merge overlapping pieces in place
  for (int k = 1; k < n_; ++k) {
    if (pieces_[k].lo <= pieces_[m].hi)
      pieces_[m].hi = std::max(pieces_[m].hi, pieces_[k].hi);
    else
      pieces_[++m] = pieces_[k];
  }
  int n = m + 1;
  while (n > IntervalValue::kMaxPieces) {  // join across the narrowest gap
    int best = 0;
    for (int k = 1; k + 1 < n; ++k)
      if (pieces_[k + 1].lo - pieces_[k].hi < pieces_[best + 1].lo - pieces_[best].hi) best = k;
    pieces_[best].hi = pieces_[best + 1].hi;
    for (int k = best + 1; k + 1 < n; ++k) pieces_[k] = pieces_[k + 1];
    --n;
  }
  for (int k = 0; k < n; ++k) out.piece_[k] = pieces_[k];
  out.count_ = n;
  return out;
}

}  // namespace isotrace::interval

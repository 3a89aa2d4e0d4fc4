// The value of an expression over a box of inputs, as interval arithmetic sees it.
//
// An IntervalValue encloses every value the expression takes on the box: a union of at most two
// closed intervals over the extended reals (two, because a pole or a jump splits the range:
// tan over a pole is (-inf, tan(hi)] u [tan(lo), inf), floor over [0.9, 1.1] is {0} u {1}, and
// keeping the gap is what lets the reference prove "no root here" right next to a pole or a
// jump). Two flags say what the intervals cannot:
//   maybe_undefined      some point of the box may lie outside the domain (sqrt or log of a
//                        negative, x/0, tan at a pole): f has no value there. Such a point is
//                        never a root, but a root can only be certified where f is defined.
//   maybe_discontinuous  f may jump somewhere on the box (a pole, floor, sign, a branch cut),
//                        so a sign change between two points does not prove a root between them.
// A value with no interval at all is certainly undefined on the whole box.
//
// Bounds are outward: computed in round-to-nearest and then widened (rounding.h). An infinite
// bound means "unbounded", never that f takes the value infinity: the reference works with the
// real function, of which the double evaluation is an approximation.
#pragma once

#include <algorithm>
#include <limits>

namespace isotrace::interval {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo = 0.0;
  double hi = 0.0;

  static Interval point(double v) { return {v, v}; }
  static Interval entire() { return {-kInf, kInf}; }
  bool contains(double v) const { return lo <= v && v <= hi; }
  double width() const { return hi - lo; }
  double mid() const;  // a finite point inside (0 for the entire line)
  bool is_point() const { return lo == hi; }
  bool finite() const { return -kInf < lo && hi < kInf; }
};

inline double Interval::mid() const {
  if (lo == -kInf && hi == kInf) return 0.0;
  if (lo == -kInf) return hi < 0.0 ? 2.0 * hi - 1.0 : -1.0;
  if (hi == kInf) return lo > 0.0 ? 2.0 * lo + 1.0 : 1.0;
  const double m = 0.5 * lo + 0.5 * hi;  // no overflow for large bounds of opposite sign
  return std::clamp(m, lo, hi);
}

inline Interval hull(Interval a, Interval b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

class IntervalValue {
 public:
  static constexpr int kMaxPieces = 2;

  IntervalValue() = default;  // certainly undefined (no value anywhere)
  explicit IntervalValue(Interval i) : piece_{i, {}}, count_(1) {}
  static IntervalValue point(double v) { return IntervalValue(Interval::point(v)); }
  static IntervalValue entire() { return IntervalValue(Interval::entire()); }

  int count() const { return count_; }
  const Interval& piece(int k) const { return piece_[k]; }
  bool maybe_undefined() const { return maybe_undefined_ || count_ == 0; }
  bool maybe_discontinuous() const { return maybe_discontinuous_; }
  bool certainly_undefined() const { return count_ == 0; }

  // Defined everywhere on the box and free of jumps: what the intermediate value theorem needs.
  bool continuous_and_defined() const { return !maybe_undefined() && !maybe_discontinuous_; }
  // Could the expression be exactly zero somewhere on the box?
  bool may_contain(double v) const;
  bool may_contain_zero() const { return may_contain(0.0); }
  // Every defined value is > 0 (or < 0). False for a certainly undefined value.
  bool certainly_positive() const { return count_ > 0 && piece_[0].lo > 0.0; }
  bool certainly_negative() const { return count_ > 0 && piece_[count_ - 1].hi < 0.0; }
  // +1 / -1 when every point of the box is defined and of that sign, 0 otherwise.
  int certain_sign() const;
  // The smallest interval holding every piece (empty value: the entire line).
  Interval hull() const;

  void set_maybe_undefined(bool v = true) { maybe_undefined_ = maybe_undefined_ || v; }
  void set_maybe_discontinuous(bool v = true) { maybe_discontinuous_ = maybe_discontinuous_ || v; }

 private:
  friend class PieceCollector;
  Interval piece_[kMaxPieces]{};
  int count_ = 0;
  bool maybe_undefined_ = false;
  bool maybe_discontinuous_ = false;
};

// Gathers the pieces an operation produces (up to 8: two pieces of each operand, two results
// each), then sorts and merges them back to at most two, joining the closest first, so the
// widest gaps, the ones that exclude a root, survive.
class PieceCollector {
 public:
  static constexpr int kCapacity = 8;

  void add(double lo, double hi);
  void add(Interval i) { add(i.lo, i.hi); }
  void mark_undefined() { undefined_ = true; }
  void mark_discontinuous() { discontinuous_ = true; }
  // Carries the operand's flags over: an op never makes a value more defined or smoother.
  void inherit(const IntervalValue& v) {
    undefined_ = undefined_ || v.maybe_undefined();
    discontinuous_ = discontinuous_ || v.maybe_discontinuous();
  }
  IntervalValue finish();

 private:
  Interval pieces_[kCapacity];
  int n_ = 0;
  bool undefined_ = false;
  bool discontinuous_ = false;
};

}  // namespace isotrace::interval

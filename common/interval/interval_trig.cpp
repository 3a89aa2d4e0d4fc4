// sin cos tan asin acos atan atan2.
#include <cmath>
#include <cstdint>

#include "common/interval/interval_ops.h"
#include "common/interval/piecewise.h"

namespace isotrace::interval {

using detail::add_libm;

namespace {

// The doubles next to pi/2 and pi bracket the true values (M_PI_2 and M_PI are below them).
const double kHalfPi = 1.5707963267948966;
const double kPi = 3.141592653589793;
const double kPiUp = next_up(kPi);

// Beyond this many multiples of pi/2 the double grid is too coarse to place the extrema.
constexpr double kMaxMultiple = 1e15;

// The integers k with k * period + offset possibly in [lo, hi], as [first, last] (last < first
// when there are none). "Possibly": x / period carries a relative error of a few ulps (the
// division, and period's own rounding), so each end is pushed out by a slack; a k that might
// be inside is counted in, which can only widen the result.
struct Multiples {
  double first, last;
  bool valid;  // false when the ends are too large (or infinite) to place multiples at all
};

Multiples multiples_in(Interval x, double period, double offset) {
  const double qlo = x.lo / period - offset, qhi = x.hi / period - offset;
  if (!(std::fabs(qlo) < kMaxMultiple && std::fabs(qhi) < kMaxMultiple)) return {0, 0, false};
  const double slack_lo = 1e-14 * (1.0 + std::fabs(qlo)), slack_hi = 1e-14 * (1.0 + std::fabs(qhi));
  return {std::ceil(qlo - slack_lo), std::floor(qhi + slack_hi), true};
}

// True when k * period + offset certainly lies strictly inside x (not within the slack).
bool strictly_inside(Interval x, double period, double offset, double k) {
  const double qlo = x.lo / period - offset, qhi = x.hi / period - offset;
  const double slack_lo = 1e-14 * (1.0 + std::fabs(qlo)), slack_hi = 1e-14 * (1.0 + std::fabs(qhi));
  return qlo + slack_lo < k && k < qhi - slack_hi;
}

int mod4(double k) {
  return static_cast<int>(((static_cast<std::int64_t>(k) % 4) + 4) % 4);
}

// sin (phase 0) or cos (phase 1): the maxima sit at k pi/2 with (k + phase) % 4 == 1, the
// minima with (k + phase) % 4 == 3.
void sincos_piece(Interval x, int phase, PieceCollector& out) {
  const Multiples m = multiples_in(x, kHalfPi, 0.0);
  if (!m.valid || m.last - m.first >= 3) return out.add(-1.0, 1.0);
  const double a = phase == 0 ? std::sin(x.lo) : std::cos(x.lo);
  const double b = phase == 0 ? std::sin(x.hi) : std::cos(x.hi);
  double lo = down(std::min(a, b), kLibmUlps), hi = up(std::max(a, b), kLibmUlps);
  for (double k = m.first; k <= m.last; k += 1.0) {
    const int r = (mod4(k) + phase) % 4;
    if (r == 1) hi = 1.0;
    if (r == 3) lo = -1.0;
  }
  out.add(std::max(lo, -1.0), std::min(hi, 1.0));
}

void tan_piece(Interval x, PieceCollector& out) {
  // Poles at pi/2 + k pi, i.e. x / pi - 1/2 an integer.
  const Multiples poles = multiples_in(x, kPi, 0.5);
  if (!poles.valid || poles.last > poles.first) {  // two poles or more: a whole period inside
    out.mark_undefined();
    out.mark_discontinuous();
    return out.add(Interval::entire());
  }
  if (poles.last < poles.first) return add_libm(out, std::tan(x.lo), std::tan(x.hi));
  out.mark_undefined();
  out.mark_discontinuous();
  // One pole. Placed clearly inside, tan rises from tan(lo) to +inf before it and from -inf to
  // tan(hi) after it; too close to an end to tell which side it is on, anything goes.
  if (!strictly_inside(x, kPi, 0.5, poles.first)) return out.add(Interval::entire());
  out.add(down(std::tan(x.lo), kLibmUlps), kInf);
  out.add(-kInf, up(std::tan(x.hi), kLibmUlps));
}

// Restricts x to asin's and acos's domain [-1, 1]; false when nothing is left.
bool unit_domain(Interval& x, PieceCollector& out) {
  if (x.lo < -1.0 || x.hi > 1.0) out.mark_undefined();
  x = {std::max(x.lo, -1.0), std::min(x.hi, 1.0)};
  return x.lo <= x.hi;
}

void atan2_piece(Interval y, Interval x, PieceCollector& out) {
  const bool y_spans_0 = y.contains(0.0), x_spans_0 = x.contains(0.0);
  if (y_spans_0 && x_spans_0) {  // the origin: every angle, and no value at the origin itself
    out.mark_undefined();
    out.mark_discontinuous();
    return out.add(-kPiUp, kPiUp);
  }
  if (y_spans_0 && x.hi < 0.0) {
    // The box meets the branch cut (the negative x axis), where the angle jumps from pi to
    // -pi. Above it the angles run from the corners at y.hi up to pi, below it from -pi up to
    // the corners at y.lo: two pieces, and the gap between them is real.
    out.mark_discontinuous();
    const double y_hi = y.hi + 0.0, y_lo = y.lo == 0.0 ? -0.0 : y.lo;  // +0 above, -0 below
    out.add(down(std::min(std::atan2(y_hi, x.lo), std::atan2(y_hi, x.hi)), kLibmUlps), kPiUp);
    out.add(-kPiUp, up(std::max(std::atan2(y_lo, x.lo), std::atan2(y_lo, x.hi)), kLibmUlps));
    return;
  }
  // Away from the origin and the cut the angle is continuous on the (convex) box, and its
  // extremes are at corners.
  const double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                       std::atan2(y.hi, x.hi)};
  double lo = c[0], hi = c[0];
  for (double v : c) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  out.add(std::max(-kPiUp, down(lo, kLibmUlps)), std::min(kPiUp, up(hi, kLibmUlps)));
}

}  // namespace

IntervalValue sin(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) { sincos_piece(x, 0, out); });
}

IntervalValue cos(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) { sincos_piece(x, 1, out); });
}

IntervalValue tan(const IntervalValue& a) {
  return detail::unary(a, tan_piece);
}

IntervalValue asin(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (unit_domain(x, out)) add_libm(out, std::asin(x.lo), std::asin(x.hi));
  });
}

IntervalValue acos(const IntervalValue& a) {
  return detail::unary(a, [](Interval x, PieceCollector& out) {
    if (unit_domain(x, out)) add_libm(out, std::acos(x.hi), std::acos(x.lo));
  });
}

IntervalValue atan(const IntervalValue& a) {
  return detail::unary(
      a, [](Interval x, PieceCollector& out) { add_libm(out, std::atan(x.lo), std::atan(x.hi)); });
}

IntervalValue atan2(const IntervalValue& y, const IntervalValue& x) {
  return detail::binary(y, x, atan2_piece);
}

}  // namespace isotrace::interval

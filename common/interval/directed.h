// + - * / and sqrt rounded down or up: the round-to-nearest result, stepped one ulp only when the
// exact result lies on that side of it. The side is known from the exact rounding error:
// TwoSum (Knuth) for sums, Dekker's TwoProduct (Veltkamp splitting, no fma needed: x86-64's
// baseline has no FMA instruction and libm's software fma is slow) for products, quotients and
// square roots. An exact result is then returned as it is: 0 + 0 stays 0 rather than becoming
// -denorm_min, which matters because sqrt(x^2 + z^2) must not look undefined on the axis.
//
// The error formulas are exact only without overflow and underflow; outside a safe range of
// magnitudes each function falls back to stepping one ulp, which is always valid.
#pragma once

#include <cmath>

#include "common/interval/rounding.h"

namespace isotrace::interval {

namespace detail {

// Magnitudes inside which TwoProduct's terms neither overflow (Veltkamp multiplies by 2^27 + 1)
// nor underflow (the error of a product near 2^e is near 2^(e-53), and must stay normal).
inline constexpr double kSplitMax = 0x1p500;
inline constexpr double kProductMin = 0x1p-900;

// The exact error of s = fl(a + b): a + b = s + e (Knuth's TwoSum, valid when s is finite).
inline double sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  hi = c - (c - a);
  lo = a - hi;
}

// The exact error of p = fl(a * b): a * b = p + e (Dekker), for |a|, |b| < kSplitMax and p
// normal enough.
inline double product_error(double a, double b, double p) {
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

inline bool product_error_exact(double a, double b, double p) {
  return std::fabs(a) < kSplitMax && std::fabs(b) < kSplitMax && std::fabs(p) >= kProductMin;
}

// The sign of a - x*y for x*y close to a (the remainder of a quotient or of a square root):
// a - fl(x*y) is exact (Sterbenz) and the sign of that minus the product's error is computed
// right, since rounding never changes the sign of a nonzero difference. 2: unknown.
inline int remainder_sign(double a, double x, double y) {
  const double p = x * y;
  if (!product_error_exact(x, y, p) || !std::isfinite(a)) return 2;
  const double d = a - p, e = product_error(x, y, p);
  return d > e ? 1 : (d < e ? -1 : 0);
}

// A rounded result r whose exact value lies above (side > 0), below (< 0) or at (0) it.
inline double down_by(double r, int side) {
  return side < 0 || side == 2 ? next_down(r) : r;
}
inline double up_by(double r, int side) {
  return side > 0 || side == 2 ? next_up(r) : r;
}

inline int sum_side(double a, double b, double s) {
  if (!std::isfinite(s)) return 2;
  const double e = sum_error(a, b, s);
  return e > 0 ? 1 : (e < 0 ? -1 : 0);
}

inline int product_side(double a, double b, double p) {
  if (a == 0.0 || b == 0.0) return 0;  // also for an infinite factor: 0 * inf is taken as 0
  if (!std::isfinite(p) || !product_error_exact(a, b, p)) return 2;
  const double e = product_error(a, b, p);
  return e > 0 ? 1 : (e < 0 ? -1 : 0);
}

// a / b = q + r / b with r = a - q b: the exact quotient is above q when r / b > 0.
inline int quotient_side(double a, double b, double q) {
  if (a == 0.0 && b != 0.0) return 0;
  if (!std::isfinite(q) || q == 0.0 || !std::isfinite(b)) return 2;
  const int r = remainder_sign(a, q, b);
  if (r == 2) return 2;
  return b > 0 ? r : -r;
}

// sqrt(a) = s exactly when a - s^2 = 0; above s when a - s^2 > 0.
inline int root_side(double a, double s) {
  if (a == 0.0) return 0;
  if (!std::isfinite(s)) return 2;
  return remainder_sign(a, s, s);
}

}  // namespace detail

inline double add_down(double a, double b) {
  const double s = a + b;
  return detail::down_by(s, detail::sum_side(a, b, s));
}
inline double add_up(double a, double b) {
  const double s = a + b;
  return detail::up_by(s, detail::sum_side(a, b, s));
}
inline double sub_down(double a, double b) {
  return add_down(a, -b);
}
inline double sub_up(double a, double b) {
  return add_up(a, -b);
}

// 0 * inf is 0 here (an infinite bound means "unbounded"; a real number times 0 is 0).
inline double mul_down(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  return detail::down_by(p, detail::product_side(a, b, p));
}
inline double mul_up(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  return detail::up_by(p, detail::product_side(a, b, p));
}

// Both directed roundings of one product or quotient, sharing the error computation.
struct Rounded {
  double down, up;
};
inline Rounded mul_rounded(double a, double b) {
  if (a == 0.0 || b == 0.0) return {0.0, 0.0};
  const double p = a * b;
  const int side = detail::product_side(a, b, p);
  return {detail::down_by(p, side), detail::up_by(p, side)};
}
inline Rounded div_rounded(double a, double b) {
  const double q = a / b;
  const int side = detail::quotient_side(a, b, q);
  return {detail::down_by(q, side), detail::up_by(q, side)};
}

inline double div_down(double a, double b) {
  const double q = a / b;
  return detail::down_by(q, detail::quotient_side(a, b, q));
}
inline double div_up(double a, double b) {
  const double q = a / b;
  return detail::up_by(q, detail::quotient_side(a, b, q));
}

// For a >= 0.
inline double sqrt_down(double a) {
  const double s = std::sqrt(a);
  return detail::down_by(s, detail::root_side(a, s));
}
inline double sqrt_up(double a) {
  const double s = std::sqrt(a);
  return detail::up_by(s, detail::root_side(a, s));
}

}  // namespace isotrace::interval

// Interval arithmetic in the marcher's own precision, for the `interval` test: Range<R> encloses
// every value an expression takes while t sweeps a segment of the ray. Each bound is rounded
// outward: on the GPU through CUDA's directed-rounding intrinsics (__fadd_rd, __fmul_ru, ...);
// on the host and in the GLSL twin (glsl/range.glsl) by computing in round-to-nearest and
// stepping the bound outward by the operation's error. Functions that are not correctly rounded
// (sin, exp, ...) are widened by their error bounds (see widen_libm below). A bound that cannot be
// given is infinite; an expression undefined on the whole segment gives NaN bounds, which contain
// no zero: no root where f has no value.
//
// Self-contained, like every header of the core: NVRTC receives it as a string.
#pragma once

#include "common/march/core_math.h"

namespace isotrace::core {

template <class R>
struct Range {
  R lo, hi;
};

template <class R>
ISOTRACE_HD inline Range<R> r_point(R v) {
  return Range<R>{v, v};
}

// t over the segment [t0, t1].
template <class R>
ISOTRACE_HD inline Range<R> r_segment(R t0, R t1) {
  return Range<R>{t0, t1};
}

template <class R>
ISOTRACE_HD inline bool r_contains_zero(Range<R> r) {
  return r.lo <= R(0) && R(0) <= r.hi;
}

// --- One ulp outward, without touching the rounding mode.
ISOTRACE_HD inline float next_up(float x) {
  if (!(x < infinity<float>())) return x;  // +inf and NaN stay
  if (x == 0.0f) return 1.40129846e-45f;   // the smallest subnormal, for either zero
  const int bits = float_bits(x);
  return bits_float(x > 0.0f ? bits + 1 : bits - 1);
}
ISOTRACE_HD inline float next_down(float x) {
  return -next_up(-x);
}
ISOTRACE_HD inline double next_up(double x) {
  if (!(x < infinity<double>())) return x;
  if (x == 0.0) return 4.9406564584124654e-324;
  const long long bits = double_bits(x);
  return bits_double(x > 0.0 ? bits + 1 : bits - 1);
}
ISOTRACE_HD inline double next_down(double x) {
  return -next_up(-x);
}

// --- The arithmetic operations, rounded down and up. On the GPU (CUDA) they are correctly
// rounded in the direction asked. Elsewhere they are computed in round-to-nearest and stepped
// outward by the error GLSL allows a driver (OpenGL Shading Language 4.50, section 4.7.1: + - *
// correctly rounded, division 2.5 ulps, sqrt as 1 / inversesqrt: 2 + 2.5 ulps), so that the
// host's bounds are the GLSL twin's to the bit and hold under any conforming driver. On the
// host the steps for division and sqrt are wider than the host's own arithmetic needs: the
// price of one set of intervals for the cpu path and the GLSL paths.
template <class R>
ISOTRACE_HD inline R step_down(R x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = next_down(x);
  return x;
}
template <class R>
ISOTRACE_HD inline R step_up(R x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = next_up(x);
  return x;
}
constexpr int kDivisionUlps = 3;
constexpr int kSqrtUlps = 5;

#if defined(__CUDA_ARCH__)
ISOTRACE_HD inline float add_down(float a, float b) {
  return __fadd_rd(a, b);
}
ISOTRACE_HD inline float add_up(float a, float b) {
  return __fadd_ru(a, b);
}
ISOTRACE_HD inline float mul_down(float a, float b) {
  return __fmul_rd(a, b);
}
ISOTRACE_HD inline float mul_up(float a, float b) {
  return __fmul_ru(a, b);
}
ISOTRACE_HD inline float div_down(float a, float b) {
  return __fdiv_rd(a, b);
}
ISOTRACE_HD inline float div_up(float a, float b) {
  return __fdiv_ru(a, b);
}
ISOTRACE_HD inline float sqrt_down(float a) {
  return __fsqrt_rd(a);
}
ISOTRACE_HD inline float sqrt_up(float a) {
  return __fsqrt_ru(a);
}
#else
ISOTRACE_HD inline float add_down(float a, float b) {
  return next_down(a + b);
}
ISOTRACE_HD inline float add_up(float a, float b) {
  return next_up(a + b);
}
ISOTRACE_HD inline float mul_down(float a, float b) {
  return next_down(a * b);
}
ISOTRACE_HD inline float mul_up(float a, float b) {
  return next_up(a * b);
}
ISOTRACE_HD inline float div_down(float a, float b) {
  return step_down(a / b, kDivisionUlps);
}
ISOTRACE_HD inline float div_up(float a, float b) {
  return step_up(a / b, kDivisionUlps);
}
ISOTRACE_HD inline float sqrt_down(float a) {
  return step_down(core_sqrt(a), kSqrtUlps);
}
ISOTRACE_HD inline float sqrt_up(float a) {
  return step_up(core_sqrt(a), kSqrtUlps);
}
#endif
// Double: host tests and experiments, correctly rounded everywhere.
ISOTRACE_HD inline double add_down(double a, double b) {
  return next_down(a + b);
}
ISOTRACE_HD inline double add_up(double a, double b) {
  return next_up(a + b);
}
ISOTRACE_HD inline double mul_down(double a, double b) {
  return next_down(a * b);
}
ISOTRACE_HD inline double mul_up(double a, double b) {
  return next_up(a * b);
}
ISOTRACE_HD inline double div_down(double a, double b) {
  return next_down(a / b);
}
ISOTRACE_HD inline double div_up(double a, double b) {
  return next_up(a / b);
}
ISOTRACE_HD inline double sqrt_down(double a) {
  return next_down(core_sqrt(a));
}
ISOTRACE_HD inline double sqrt_up(double a) {
  return next_up(core_sqrt(a));
}

template <class R>
ISOTRACE_HD inline R min4(R a, R b, R c, R d) {
  return core_min(core_min(a, b), core_min(c, d));
}
template <class R>
ISOTRACE_HD inline R max4(R a, R b, R c, R d) {
  return core_max(core_max(a, b), core_max(c, d));
}

// NaN in either bound of an operand makes the result NaN: undefined stays undefined.
template <class R>
ISOTRACE_HD inline Range<R> r_nan() {
  const R n = infinity<R>() - infinity<R>();
  return Range<R>{n, n};
}
template <class R>
ISOTRACE_HD inline Range<R> r_entire() {
  return Range<R>{-infinity<R>(), infinity<R>()};
}

template <class R>
ISOTRACE_HD inline Range<R> r_add(Range<R> a, Range<R> b) {
  return Range<R>{add_down(a.lo, b.lo), add_up(a.hi, b.hi)};
}
template <class R>
ISOTRACE_HD inline Range<R> r_sub(Range<R> a, Range<R> b) {
  return Range<R>{add_down(a.lo, -b.hi), add_up(a.hi, -b.lo)};
}
template <class R>
ISOTRACE_HD inline Range<R> r_neg(Range<R> a) {
  return Range<R>{-a.hi, -a.lo};
}

// The product of two bounds, rounded down and up; 0 * inf counts as 0 (an unbounded factor
// against an exact zero bound), so that [0, 0] * [1, inf] stays [0, 0].
template <class R>
ISOTRACE_HD inline R mul_bound_down(R a, R b) {
  return (a == R(0) || b == R(0)) ? R(0) : mul_down(a, b);
}
template <class R>
ISOTRACE_HD inline R mul_bound_up(R a, R b) {
  return (a == R(0) || b == R(0)) ? R(0) : mul_up(a, b);
}

template <class R>
ISOTRACE_HD inline Range<R> r_mul(Range<R> a, Range<R> b) {
  if (is_nan(a.lo) || is_nan(b.lo)) return r_nan<R>();
  const R lo = min4(mul_bound_down(a.lo, b.lo), mul_bound_down(a.lo, b.hi),
                    mul_bound_down(a.hi, b.lo), mul_bound_down(a.hi, b.hi));
  const R hi = max4(mul_bound_up(a.lo, b.lo), mul_bound_up(a.lo, b.hi), mul_bound_up(a.hi, b.lo),
                    mul_bound_up(a.hi, b.hi));
  return Range<R>{lo, hi};
}

// A divisor range that holds zero gives the whole line: a pole may lie inside.
template <class R>
ISOTRACE_HD inline Range<R> r_div(Range<R> a, Range<R> b) {
  if (is_nan(a.lo) || is_nan(b.lo)) return r_nan<R>();
  if (b.lo <= R(0) && R(0) <= b.hi) return r_entire<R>();
  const R lo =
      min4(div_down(a.lo, b.lo), div_down(a.lo, b.hi), div_down(a.hi, b.lo), div_down(a.hi, b.hi));
  const R hi = max4(div_up(a.lo, b.lo), div_up(a.lo, b.hi), div_up(a.hi, b.lo), div_up(a.hi, b.hi));
  return Range<R>{lo, hi};
}

// The part of the operand where sqrt is defined; all negative: undefined.
template <class R>
ISOTRACE_HD inline Range<R> r_sqrt(Range<R> a) {
  if (!(a.hi >= R(0))) return r_nan<R>();
  return Range<R>{a.lo > R(0) ? sqrt_down(a.lo) : R(0), sqrt_up(a.hi)};
}

template <class R>
ISOTRACE_HD inline Range<R> r_abs(Range<R> a) {
  if (a.lo >= R(0)) return a;
  if (a.hi <= R(0)) return r_neg(a);
  return Range<R>{R(0), core_max(-a.lo, a.hi)};
}

template <class R>
ISOTRACE_HD inline Range<R> r_min(Range<R> a, Range<R> b) {
  return Range<R>{core_min(a.lo, b.lo), core_min(a.hi, b.hi)};
}
template <class R>
ISOTRACE_HD inline Range<R> r_max(Range<R> a, Range<R> b) {
  return Range<R>{core_max(a.lo, b.lo), core_max(a.hi, b.hi)};
}

template <class R>
ISOTRACE_HD inline Range<R> r_floor(Range<R> a) {
  return Range<R>{core_floor(a.lo), core_floor(a.hi)};
}

template <class R>
ISOTRACE_HD inline R sign_of(R x) {
  return x > R(0) ? R(1) : (x < R(0) ? R(-1) : R(0));
}
template <class R>
ISOTRACE_HD inline Range<R> r_sign(Range<R> a) {
  return Range<R>{sign_of(a.lo), sign_of(a.hi)};
}

// --- Functions that are not correctly rounded: each bound computed in round-to-nearest and
// widened by the function's error. The bound assumed, relative: (4 + 2 |x|) ulps of the result,
// which is GLSL's documented bound for exp ((3 + 2 |x|) ulps) with a margin, and above glibc's
// and CUDA's documented 1 to 2 ulps for these functions in float; absolute: 2^-20 (1 + |x|),
// which covers the fast approximations a GPU driver uses for GLSL's sin and cos (whose precision
// GLSL leaves open) and CUDA's -use_fast_math intrinsics (CUDA documents 2^-21.41 for __sinf
// on [-pi, pi], growing with |x| outside it).
template <class R>
ISOTRACE_HD inline R libm_error(R value, R argument) {
  const R x = core_abs(argument);
  return R(1.2e-7) * (R(4) + R(2) * x) * core_abs(value) + R(9.6e-7) * (R(1) + x);
}
template <class R>
ISOTRACE_HD inline Range<R> widen_libm(R lo, R hi, R arg_lo, R arg_hi) {
  return Range<R>{add_down(lo, -libm_error(lo, arg_lo)), add_up(hi, libm_error(hi, arg_hi))};
}

template <class R>
ISOTRACE_HD inline Range<R> r_exp(Range<R> a) {
  if (is_nan(a.lo)) return a;
  const Range<R> r = widen_libm(core_exp(a.lo), core_exp(a.hi), a.lo, a.hi);
  return Range<R>{core_max(r.lo, R(0)), r.hi};
}

// log of the positive part; an operand with no positive part is undefined.
template <class R>
ISOTRACE_HD inline Range<R> r_log(Range<R> a) {
  if (!(a.hi > R(0))) return r_nan<R>();
  const R lo = a.lo > R(0) ? core_log(a.lo) : -infinity<R>();
  return widen_libm(lo, core_log(a.hi), a.lo, a.hi);
}

// x^y for a real y as exp(y log x): defined for x > 0 (an integer power was expanded into
// products before code generation).
template <class R>
ISOTRACE_HD inline Range<R> r_pow(Range<R> x, Range<R> y) {
  return r_exp(r_mul(y, r_log(x)));
}

// sin over [lo, hi]: the end values, and the extremes +-1 wherever a peak or a trough lies
// inside, found from the quarter turns the range spans.
template <class R>
ISOTRACE_HD inline Range<R> r_sin(Range<R> a) {
  if (is_nan(a.lo)) return a;
  const R two_pi = R(6.283185307179586);
  if (!(a.hi - a.lo < two_pi) || !(core_abs(a.lo) < R(1e6)) || !(core_abs(a.hi) < R(1e6)))
    return Range<R>{R(-1), R(1)};
  R lo = core_min(core_sin(a.lo), core_sin(a.hi));
  R hi = core_max(core_sin(a.lo), core_sin(a.hi));
  // A peak at pi/2 + 2 k pi, a trough at -pi/2 + 2 k pi. The first of each at or past a.lo:
  // rounded conservatively, so that one just outside the range may count (widening only).
  const R half_pi = R(1.5707963267948966);
  const R k_peak = core_ceil((a.lo - half_pi) / two_pi - R(1e-6));
  const R k_trough = core_ceil((a.lo + half_pi) / two_pi - R(1e-6));
  if (half_pi + two_pi * k_peak <= a.hi + R(1e-6) * (R(1) + core_abs(a.hi))) hi = R(1);
  if (-half_pi + two_pi * k_trough <= a.hi + R(1e-6) * (R(1) + core_abs(a.hi))) lo = R(-1);
  const Range<R> r = widen_libm(lo, hi, a.lo, a.hi);
  return Range<R>{core_max(r.lo, R(-1)), core_min(r.hi, R(1))};
}

template <class R>
ISOTRACE_HD inline Range<R> r_cos(Range<R> a) {
  // cos x = sin(x + pi/2), the shift rounded outward so that it can only widen.
  const R half_pi = R(1.5707963267948966);
  return r_sin(Range<R>{add_down(a.lo, half_pi), add_up(a.hi, half_pi)});
}

// tan is increasing between poles at pi/2 + k pi; a range that may hold one gives the line.
template <class R>
ISOTRACE_HD inline Range<R> r_tan(Range<R> a) {
  if (is_nan(a.lo)) return a;
  const R pi = R(3.141592653589793);
  const R half_pi = R(1.5707963267948966);
  const R k_lo = core_floor((a.lo + half_pi) / pi);
  const R k_hi = core_floor((a.hi + half_pi) / pi);
  if (!(a.hi - a.lo < pi) || k_lo != k_hi || !(core_abs(a.hi) < R(1e6))) return r_entire<R>();
  return widen_libm(core_tan(a.lo), core_tan(a.hi), a.lo, a.hi);
}

// asin and acos on the part of the operand inside [-1, 1]; outside it they are undefined.
template <class R>
ISOTRACE_HD inline Range<R> r_asin(Range<R> a) {
  if (!(a.hi >= R(-1)) || !(a.lo <= R(1))) return r_nan<R>();
  const R lo = core_max(a.lo, R(-1)), hi = core_min(a.hi, R(1));
  return widen_libm(core_asin(lo), core_asin(hi), lo, hi);
}
template <class R>
ISOTRACE_HD inline Range<R> r_acos(Range<R> a) {
  if (!(a.hi >= R(-1)) || !(a.lo <= R(1))) return r_nan<R>();
  const R lo = core_max(a.lo, R(-1)), hi = core_min(a.hi, R(1));
  return widen_libm(core_acos(hi), core_acos(lo), lo, hi);
}
template <class R>
ISOTRACE_HD inline Range<R> r_atan(Range<R> a) {
  if (is_nan(a.lo)) return a;
  return widen_libm(core_atan(a.lo), core_atan(a.hi), a.lo, a.hi);
}

// atan2(y, x): over a box that touches the branch cut (x <= 0 with y changing sign) or the
// origin, anything in [-pi, pi]; for x > 0 it is atan(y / x); otherwise the extremes lie at
// the box's corners.
template <class R>
ISOTRACE_HD inline Range<R> r_atan2(Range<R> y, Range<R> x) {
  if (is_nan(y.lo) || is_nan(x.lo)) return r_nan<R>();
  const R pi = R(3.141592653589793);
  if (x.lo <= R(0) && y.lo <= R(0) && y.hi >= R(0)) return Range<R>{-pi, pi};
  const R a = core_atan2(y.lo, x.lo), b = core_atan2(y.lo, x.hi);
  const R c = core_atan2(y.hi, x.lo), d = core_atan2(y.hi, x.hi);
  const Range<R> r = widen_libm(min4(a, b, c, d), max4(a, b, c, d), R(1), R(1));
  return Range<R>{core_max(r.lo, -pi - R(1e-6)), core_min(r.hi, pi + R(1e-6))};
}

}  // namespace isotrace::core

// Reduced affine arithmetic for the `affine` test (after Knoll et al., "Fast and robust ray
// tracing of general implicit surfaces using interval arithmetic", 2009, who ran reduced affine
// arithmetic on the GPU). On a ray segment every value depends on one quantity only, t in
// [t0, t1] = m + h e with e in [-1, 1], so a value is kept as
//     c0 + c1 e + [-r, r]
// the affine part in the one noise symbol e, and a radius r gathering everything non-linear and
// every rounding error. The repeated x, y, z of an expression then stay correlated through e,
// where interval arithmetic treats each occurrence as independent: x - x is exactly 0 here, and
// the bounds of a polynomial over a short segment are close to its true range.
//
// Multiplication keeps the linear part and bounds the rest: (a0 + a1 e + ra)(b0 + b1 e + rb)
// = a0 b0 + (a0 b1 + a1 b0) e + [|a0| rb + |b0| ra + (|a1| + ra)(|b1| + rb)]. Every other
// operation goes through interval arithmetic (range.h) and comes back as a centre and a radius.
// The centre and the slope are computed in round-to-nearest; the radius takes each of their
// rounding errors (half an ulp, counted as a full ulp: 2^-23 relative in float) and is summed
// rounding upward, so the form encloses the exact value wherever range.h's bounds do.
//
// Self-contained, like every header of the core: NVRTC receives it as a string.
#pragma once

#include "common/march/range.h"

namespace isotrace::core {

template <class R>
struct Affine {
  R c0, c1, r;
};

// The relative size of a rounding error, counted as a whole ulp.
template <class R>
ISOTRACE_HD inline R rounding_unit() {
  return sizeof(R) == sizeof(float) ? R(1.1920929e-7) : R(2.220446049250313e-16);
}
template <class R>
ISOTRACE_HD inline R round_error(R x) {
  return mul_up(core_abs(x), rounding_unit<R>());
}

template <class R>
ISOTRACE_HD inline Affine<R> a_point(R v) {
  return Affine<R>{v, R(0), R(0)};
}

// t over [t0, t1]: centre m, half-width h, and a radius covering their rounding.
template <class R>
ISOTRACE_HD inline Affine<R> a_segment(R t0, R t1) {
  const R m = R(0.5) * (t0 + t1);
  const R h = R(0.5) * (t1 - t0);
  const R gap = core_max(core_abs(m - h - t0), core_abs(m + h - t1));
  return Affine<R>{m, h, add_up(gap, add_up(round_error(m), round_error(h)))};
}

// Every value the form can take.
template <class R>
ISOTRACE_HD inline Range<R> a_range(Affine<R> a) {
  const R spread = add_up(core_abs(a.c1), a.r);
  return Range<R>{add_down(a.c0, -spread), add_up(a.c0, spread)};
}

// A range as a form with no slope: its centre and the radius that reaches both bounds.
template <class R>
ISOTRACE_HD inline Affine<R> a_from_range(Range<R> r) {
  if (is_nan(r.lo) || is_nan(r.hi)) return Affine<R>{r.lo, R(0), r.lo};
  if (!(r.lo > -infinity<R>()) || !(r.hi < infinity<R>()))
    return Affine<R>{R(0), R(0), infinity<R>()};
  const R c = R(0.5) * r.lo + R(0.5) * r.hi;
  return Affine<R>{c, R(0), core_max(add_up(r.hi, -c), add_up(c, -r.lo))};
}

template <class R>
ISOTRACE_HD inline bool a_contains_zero(Affine<R> a) {
  return r_contains_zero(a_range(a));
}

template <class R>
ISOTRACE_HD inline Affine<R> a_add(Affine<R> a, Affine<R> b) {
  const R c0 = a.c0 + b.c0, c1 = a.c1 + b.c1;
  const R r = add_up(add_up(a.r, b.r), add_up(round_error(c0), round_error(c1)));
  return Affine<R>{c0, c1, r};
}
template <class R>
ISOTRACE_HD inline Affine<R> a_neg(Affine<R> a) {
  return Affine<R>{-a.c0, -a.c1, a.r};
}
template <class R>
ISOTRACE_HD inline Affine<R> a_sub(Affine<R> a, Affine<R> b) {
  return a_add(a, a_neg(b));
}

template <class R>
ISOTRACE_HD inline Affine<R> a_mul(Affine<R> a, Affine<R> b) {
  const R c0 = a.c0 * b.c0;
  const R p = a.c0 * b.c1, q = a.c1 * b.c0;
  const R c1 = p + q;
  // The non-linear rest, then every rounding error of c0, p, q and c1.
  const R rest =
      add_up(add_up(mul_bound_up(core_abs(a.c0), b.r), mul_bound_up(core_abs(b.c0), a.r)),
             mul_bound_up(add_up(core_abs(a.c1), a.r), add_up(core_abs(b.c1), b.r)));
  const R rounding =
      add_up(add_up(round_error(c0), round_error(c1)), add_up(round_error(p), round_error(q)));
  return Affine<R>{c0, c1, add_up(rest, rounding)};
}

// The operations affine arithmetic does not keep linear, through their interval extensions.
template <class R>
ISOTRACE_HD inline Affine<R> a_div(Affine<R> a, Affine<R> b) {
  return a_from_range(r_div(a_range(a), a_range(b)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_sqrt(Affine<R> a) {
  return a_from_range(r_sqrt(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_abs(Affine<R> a) {
  return a_from_range(r_abs(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_floor(Affine<R> a) {
  return a_from_range(r_floor(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_sign(Affine<R> a) {
  return a_from_range(r_sign(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_exp(Affine<R> a) {
  return a_from_range(r_exp(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_log(Affine<R> a) {
  return a_from_range(r_log(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_sin(Affine<R> a) {
  return a_from_range(r_sin(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_cos(Affine<R> a) {
  return a_from_range(r_cos(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_tan(Affine<R> a) {
  return a_from_range(r_tan(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_asin(Affine<R> a) {
  return a_from_range(r_asin(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_acos(Affine<R> a) {
  return a_from_range(r_acos(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_atan(Affine<R> a) {
  return a_from_range(r_atan(a_range(a)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_atan2(Affine<R> a, Affine<R> b) {
  return a_from_range(r_atan2(a_range(a), a_range(b)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_pow(Affine<R> a, Affine<R> b) {
  return a_from_range(r_pow(a_range(a), a_range(b)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_min(Affine<R> a, Affine<R> b) {
  return a_from_range(r_min(a_range(a), a_range(b)));
}
template <class R>
ISOTRACE_HD inline Affine<R> a_max(Affine<R> a, Affine<R> b) {
  return a_from_range(r_max(a_range(a), a_range(b)));
}

}  // namespace isotrace::core

// The root refiners of methods.h, one specialisation each. A refiner narrows a bracket [lo, hi]
// (f changes sign across it) until it is at most `tol` wide, under a cap of `max_iter`
// iterations. It keeps the bracket (not just an estimate) because the validity check reads |f|
// at the final bracket ends: a root makes them fall, a pole makes them grow, a jump keeps them.
//
// `fn` is any callable R(R t) marked ISOTRACE_HD (on the ray: f(o + t d), counting evaluations).
// To add a refiner: a row in ISOTRACE_REFINERS (methods.h) and one specialisation here.
#pragma once

#include "common/march/core_math.h"
#include "common/march/methods.h"

namespace isotrace::core {

template <class R>
struct Bracket {
  R lo, hi;      // lo <= hi
  R f_lo, f_hi;  // sign_change(f_lo, f_hi), or both 0 once the root was hit exactly
};

template <class R>
struct Refined {
  Bracket<R> bracket;  // the final bracket
  R t;                 // the refiner's estimate of the root, inside the bracket
  int iterations;      // bisection: halvings; ridders: Ridders steps (two evaluations each)
};

// Keeps the half of the bracket that still changes sign; a point outside it changes nothing.
// An exact zero collapses the bracket onto that point.
template <class R>
ISOTRACE_HD inline void narrow(Bracket<R>& br, R p, R fp) {
  if (!(p > br.lo && p < br.hi)) return;
  if (fp == R(0)) {
    br = Bracket<R>{p, p, fp, fp};
  } else if (sign_change(br.f_lo, fp)) {
    br.hi = p;
    br.f_hi = fp;
  } else {
    br.lo = p;
    br.f_lo = fp;
  }
}

template <Refiner REFINE>
struct RefinerRule;

// `bisection`: one evaluation per halving, so exactly ceil(log2(width / tol)) of them (fewer only
// when f is exactly zero at a midpoint, or the bracket reaches the resolution of R).
template <>
struct RefinerRule<Refiner::bisection> {
  template <class R, class Fn>
  ISOTRACE_HD static Refined<R> refine(const Fn& fn, Bracket<R> br, R tol, int max_iter) {
    int it = 0;
    while (it < max_iter && br.hi - br.lo > tol) {
      const R m = R(0.5) * (br.lo + br.hi);
      if (!(m > br.lo && m < br.hi)) break;  // no representable midpoint left
      ++it;
      narrow(br, m, fn(m));
    }
    return Refined<R>{br, R(0.5) * (br.lo + br.hi), it};
  }
};

// `ridders`: Ridders' method (Numerical Recipes, zriddr). Each step evaluates the midpoint m,
// then the root of the exponential fit through (lo, m, hi): x = m + (m - lo) sign(f_lo - f_hi)
// f_m / sqrt(f_m^2 - f_lo f_hi), which lies inside the bracket. The bracket keeps the tightest
// sign change among lo, m, x, hi, so it at least halves each step while x converges
// quadratically. A rounded x outside the bracket (or NaN from a NaN f) is dropped, and the step
// is a plain bisection.
//
// x converges much faster than the bracket closes: x tends to approach the root from one
// side, so the far end only halves per step. Where zriddr would stop (|x - x_prev| <= tol), one
// probe at x +- tol/2, towards the far end, closes the bracket onto x, usually to tol/2.
template <>
struct RefinerRule<Refiner::ridders> {
  template <class R, class Fn>
  ISOTRACE_HD static Refined<R> refine(const Fn& fn, Bracket<R> br, R tol, int max_iter) {
    R t = R(0.5) * (br.lo + br.hi);
    R x_prev = R(0);
    bool have_prev = false;
    int it = 0;
    while (it < max_iter && br.hi - br.lo > tol) {
      const R lo = br.lo, f_lo = br.f_lo, f_hi = br.f_hi;
      const R m = R(0.5) * (br.lo + br.hi);
      if (!(m > br.lo && m < br.hi)) break;
      ++it;
      const R fm = fn(m);
      t = m;
      narrow(br, m, fm);
      if (fm == R(0)) break;
      const R s = core_sqrt(fm * fm - f_lo * f_hi);
      if (!(s > R(0))) continue;
      const R x = m + (m - lo) * ((f_lo >= f_hi ? R(1) : R(-1)) * fm / s);
      if (!(x >= br.lo && x <= br.hi)) continue;  // outside (rounding) or NaN: bisection only
      t = x;
      if (x > br.lo && x < br.hi) {  // at an end, x was evaluated already
        const R fx = fn(x);
        narrow(br, x, fx);
        if (fx == R(0)) break;
      }
      if (have_prev && core_abs(x - x_prev) <= tol && br.hi - br.lo > tol) {
        const R probe = x - br.lo < br.hi - x ? x + R(0.5) * tol : x - R(0.5) * tol;
        if (probe > br.lo && probe < br.hi) narrow(br, probe, fn(probe));
      }
      x_prev = x;
      have_prev = true;
    }
    return Refined<R>{br, t, it};
  }
};

}  // namespace isotrace::core

// The root refiners of methods.h, one specialisation each. A refiner narrows a bracket [lo, hi]
// (f changes sign across it) until it is at most `tol` wide, under a cap of `max_iter`
// iterations. It keeps the bracket (not just an estimate) because the validity check reads |f|
// at the final bracket ends: a root makes them fall, a pole makes them grow, a jump keeps them.
//
// `fn` is any callable R(R t) marked ISOTRACE_HD (on the ray: f(o + t d), counting evaluations);
// a refiner whose kUsesDerivative is set also calls fn.with_slope(t, df_dt), f and df/dt at t
// (march_core.h, RayFunction), so its program generates the surfaces' f_dfdt.
// To add a refiner: a row in ISOTRACE_REFINERS (methods.h), one specialisation here and its GLSL
// twin common/march/glsl/refine_<name>.glsl.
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
  int iterations;      // what max_iter caps: halvings, Ridders steps (two evaluations each),
                       // or points evaluated (illinois, newton, brent)
};

// What a refiner reads besides f: the default, f alone.
struct FOnlyRefiner {
  static constexpr bool kUsesDerivative = false;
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
struct RefinerRule<Refiner::bisection> : FOnlyRefiner {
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
struct RefinerRule<Refiner::ridders> : FOnlyRefiner {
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

// `illinois`: regula falsi with the Illinois modification (Dowell and Jarratt, BIT 11, 1971).
// The next point is where the chord through the bracket's ends crosses zero,
//   x = hi - g_hi (hi - lo) / (g_hi - g_lo),
// g being the ends' weights: their f, except that an end kept through two steps in a row has its
// weight halved. That pulls the next chord towards the kept end, past the root, so the bracket
// closes from both sides; plain regula falsi keeps one end for ever on a convex f and only its
// estimate converges. Order about 1.44 per evaluation. The bracket keeps the true f at its ends
// (the validity check reads them); only the weights are halved. A chord whose zero rounds
// outside the bracket, or is NaN (an end's f infinite or NaN, as at a pole), gives way to a
// bisection step, which resets the weights; so do three chord steps that together failed to
// halve the bracket. Without that safeguard a bracket whose ends' |f| differ by orders of
// magnitude (exp(30 t) - 2 on [-1, 1]: 2 against 1e13) crawls from the small end, one halving
// of the large weight per step: 52 evaluations to 1e-12 where bisection takes 41, and under
// max_refine a bracket too wide for the validity check to call a genuine root valid.
template <>
struct RefinerRule<Refiner::illinois> : FOnlyRefiner {
  template <class R, class Fn>
  ISOTRACE_HD static Refined<R> refine(const Fn& fn, Bracket<R> br, R tol, int max_iter) {
    R g_lo = br.f_lo, g_hi = br.f_hi;
    int kept = 0;  // the end the last chord step kept: -1 lo, +1 hi, 0 none (start, bisection)
    R mark = br.hi - br.lo;  // the width three chord steps ago
    int chords = 0;          // chord steps since then
    R t = R(0.5) * (br.lo + br.hi);
    bool have_chord = false;  // t is the last chord step's point
    int it = 0;
    while (it < max_iter && br.hi - br.lo > tol) {
      R x = br.hi - g_hi * (br.hi - br.lo) / (g_hi - g_lo);
      bool chord = x > br.lo && x < br.hi;
      if (chords == 3) {  // three chord steps that did not halve the bracket: bisect once
        chord = chord && R(2) * (br.hi - br.lo) <= mark;
        mark = br.hi - br.lo;
        chords = 0;
      }
      if (!chord) {
        x = R(0.5) * (br.lo + br.hi);
        if (!(x > br.lo && x < br.hi)) break;  // no representable midpoint left
      }
      ++it;
      const R fx = fn(x);
      narrow(br, x, fx);
      if (fx == R(0)) {
        t = x;
        break;
      }
      if (!chord) {
        t = x;
        g_lo = br.f_lo;
        g_hi = br.f_hi;
        kept = 0;
        continue;
      }
      // The chord's zeros converge long before the far end moves (in float it cannot move once
      // they agree to the last bit): once two in a row lie within tol / 2, one probe tol / 2
      // past the newer, towards the far end, closes the bracket onto it, as Ridders' does.
      // A probe that fails to close it means the chord stalled short of the root (a multiple
      // root flattens f): the next step bisects.
      if (have_chord && core_abs(x - t) <= R(0.5) * tol && br.hi - br.lo > tol) {
        const R probe = x - br.lo < br.hi - x ? x + R(0.5) * tol : x - R(0.5) * tol;
        if (probe > br.lo && probe < br.hi) narrow(br, probe, fn(probe));
        if (br.hi - br.lo > tol) {
          chords = 3;
          mark = R(0);
        }
      }
      t = x;
      have_chord = true;
      ++chords;
      if (br.lo == x) {  // x replaced lo: hi was kept
        g_lo = fx;
        if (kept == 1) g_hi = R(0.5) * g_hi;
        kept = 1;
      } else {  // x replaced hi: lo was kept
        g_hi = fx;
        if (kept == -1) g_lo = R(0.5) * g_lo;
        kept = -1;
      }
    }
    // A probe that did not close the bracket moved an end past the last chord zero: the
    // estimate stays inside the bracket (on a triple root the budget can run out there).
    return Refined<R>{br, core_min(core_max(t, br.lo), br.hi), it};
  }
};

// `newton`: Newton's method on f along the ray, safeguarded by the bracket (Numerical Recipes,
// rtsafe). From the estimate x (the midpoint first) the next point is x - f(x) / f'(x), with
// f' = df/dt from the surface's derivative code, the f_dfdt the Taylor test reads. A Newton point
// outside the bracket (or NaN: a zero or NaN slope), or a Newton step more than half the step
// before last (rtsafe's test: it is not converging quadratically), gives way to a bisection
// step. Every point is evaluated with its slope and narrows the bracket, so the sign change is
// never lost. Newton approaches the root from one side, so the far end would barely move: once
// the next step is within tol / 2, one probe at tol / 2 past the Newton point, towards the far
// end (f alone), closes the bracket onto it instead, as Ridders' probe does.
// Cost: a point with its slope counts two evaluations (with_slope), the probe one. The
// derivative code adds about as much arithmetic as f itself (isotrace check prints both
// programs' operation counts), and a refiner that reads it must not look cheaper than one that
// reads f alone by getting it for free. (The Taylor test's samples, which carry the slope too,
// count one each: the slope is what makes them samples of that test.)
template <>
struct RefinerRule<Refiner::newton> {
  static constexpr bool kUsesDerivative = true;

  template <class R, class Fn>
  ISOTRACE_HD static Refined<R> refine(const Fn& fn, Bracket<R> br, R tol, int max_iter) {
    R step_before = br.hi - br.lo, step_last = step_before;  // rtsafe's dxold and dx
    R x = R(0.5) * (br.lo + br.hi);
    if (!(max_iter > 0 && br.hi - br.lo > tol && x > br.lo && x < br.hi))
      return Refined<R>{br, x, 0};
    R df = R(0);
    R fx = fn.with_slope(x, df);
    int it = 1;
    narrow(br, x, fx);
    while (fx != R(0) && it < max_iter && br.hi - br.lo > tol) {
      R next = x - fx / df;
      R step = core_abs(next - x);
      bool newton = next > br.lo && next < br.hi && R(2) * step <= step_before;
      ++it;
      if (next >= br.lo && next <= br.hi && step <= R(0.5) * tol) {
        // Converged: the root lies within about a step of `next`. A probe tol / 2 past it,
        // towards the far end, closes the bracket onto it; where it does not, `next` is
        // evaluated as usual, or bisection takes over if the probe moved the bracket past it.
        const R probe = next - br.lo < br.hi - next ? next + R(0.5) * tol : next - R(0.5) * tol;
        if (probe > br.lo && probe < br.hi) narrow(br, probe, fn(probe));
        if (br.hi - br.lo <= tol) {
          x = next;
          break;
        }
        newton = next > br.lo && next < br.hi;
      }
      if (!newton) {
        next = R(0.5) * (br.lo + br.hi);
        if (!(next > br.lo && next < br.hi)) break;  // no representable midpoint left
        step = R(0.5) * (br.hi - br.lo);
      }
      step_before = step_last;
      step_last = step;
      x = next;
      fx = fn.with_slope(x, df);
      narrow(br, x, fx);
    }
    return Refined<R>{br, x, it};
  }
};

// `brent`: Brent's method (R. P. Brent, "Algorithms for Minimization without Derivatives",
// 1973, chapter 4; Numerical Recipes, zbrent). b is the best estimate so far, c a point on the
// other side of the root (so b and c are the bracket), a the previous b. Each step is inverse
// quadratic interpolation through a, b, c (the secant when a = c), accepted only when it lands
// well inside the bracket and shrinks faster than the step before last; otherwise bisection.
// A step shorter than tol / 2 is taken as tol / 2 towards c, which is what closes the bracket
// (the root then lies between the new b and the old one). zbrent's 2 eps |b| term is left out:
// a step that rounds to b bisects instead, and the loop stops where no midpoint is left.
// One evaluation per step.
template <>
struct RefinerRule<Refiner::brent> : FOnlyRefiner {
  template <class R, class Fn>
  ISOTRACE_HD static Refined<R> refine(const Fn& fn, Bracket<R> br, R tol, int max_iter) {
    R a = br.lo, fa = br.f_lo, b = br.hi, fb = br.f_hi, c = a, fc = fa;
    R d = b - a, e = d;  // the last step and the one before
    const R half_tol = R(0.5) * tol;
    int it = 0;
    // Each pass but the last evaluates once, so max_iter + 1 passes bound the loop.
    for (int pass = 0; pass <= max_iter; ++pass) {
      if (!sign_change(fb, fc)) {  // b crossed the root: a, the previous b, is beyond it
        c = a;
        fc = fa;
        d = b - a;
        e = d;
      }
      if (core_abs(fc) < core_abs(fb)) {  // b is the end with the smaller |f|
        a = b;
        b = c;
        c = a;
        fa = fb;
        fb = fc;
        fc = fa;
      }
      const R xm = R(0.5) * (c - b);
      if (fb == R(0) || core_abs(xm) <= half_tol || it >= max_iter) break;
      if (core_abs(e) >= half_tol && core_abs(fa) > core_abs(fb)) {
        const R s = fb / fa;
        R p, q;
        if (a == c) {  // secant
          p = R(2) * xm * s;
          q = R(1) - s;
        } else {  // inverse quadratic interpolation
          const R qa = fa / fc, r = fb / fc;
          p = s * (R(2) * xm * qa * (qa - r) - (b - a) * (r - R(1)));
          q = (qa - R(1)) * (r - R(1)) * (s - R(1));
        }
        if (p > R(0)) q = -q;
        p = core_abs(p);
        if (R(2) * p < core_min(R(3) * xm * q - core_abs(half_tol * q), core_abs(e * q))) {
          e = d;
          d = p / q;
        } else {
          d = xm;
          e = d;
        }
      } else {
        d = xm;
        e = d;
      }
      R next = b + (core_abs(d) > half_tol ? d : (xm > R(0) ? half_tol : -half_tol));
      if (!(core_min(b, c) < next && next < core_max(b, c))) {
        // A step below the resolution of R (tol / 2 under half an ulp of b, as on a leaf a few
        // ulps wide): bisect, so that the bracket still closes from c's side; stopping here
        // would leave c's |f| as it started, and the validity check would call the root
        // invalid.
        next = R(0.5) * (b + c);
        d = xm;
        e = d;
        if (!(core_min(b, c) < next && next < core_max(b, c))) break;  // no midpoint left
      }
      a = b;
      fa = fb;
      b = next;
      ++it;
      fb = fn(b);
    }
    if (fb == R(0)) return Refined<R>{Bracket<R>{b, b, fb, fb}, b, it};
    const Bracket<R> out = b < c ? Bracket<R>{b, c, fb, fc} : Bracket<R>{c, b, fc, fb};
    return Refined<R>{out, b, it};
  }
};

}  // namespace isotrace::core

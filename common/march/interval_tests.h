// The interval tests of methods.h, one specialisation each. A test decides two things on the
// march over one surface's bounds: how far the next step goes, and whether a root may lie in an
// interval [a, b] of the ray (its end samples, and for some tests the surface over the whole
// interval). It is a compile-time choice (a template argument of the marcher), so a kernel built
// for one test contains no code of the others, and a sign-test kernel never evaluates df/dt.
//
// Each rule says:
//   kUsesDerivative   the samples carry df/dt (the surfaces' f_dfdt is called instead of f)
//   kUsesRange        it reads the surfaces' interval extension f_range over [a, b]
//   kUsesAffine       it reads the surfaces' affine extension f_affine over [a, b]
//   kUsesSlopeRange   it reads the interval extension of df/dt, f_slope_range, over a segment
//   kUsesRayPoly      it reads f along the ray as a polynomial in t, ray_poly (ray_poly.h)
//   kFixedStep        every step is the plan's fixed `step` (FixedStep's own step, begin and
//                     check; a rule that defines its own sets it false, and its GLSL twin
//                     defines TestState, test_begin, test_step and test_check itself)
//   kNeverMisses      a leaf at the split depth that still fires without a sign change may hold
//                     a root (a tangent contact, two roots closer than the leaf): it is searched
//                     (march_core.h, search_leaf) and counted as uncertain
//   State<R>          what it keeps from one step to the next along one surface's march
//   begin(...)        sets the state up at the first sample
//   step(...)         the length of the next step from sample a (the fixed `step` for most)
//   check(...)        looks at a step once taken (counts a broken promise as uncertain)
//   widen(...)        the bracket handed to the refiner, from the one found across a step
//   fires(...)        the test itself; what it evaluates is added to the tally
//
// To add a test: a row in ISOTRACE_INTERVAL_TESTS (methods.h), one specialisation here and its
// GLSL twin common/march/glsl/test_<name>.glsl.
#pragma once

#include "common/march/affine.h"
#include "common/march/camera.h"
#include "common/march/methods.h"
#include "common/march/range.h"
#include "common/march/ray_poly.h"
#include "common/march/refiners.h"
#include "common/march/scene_data.h"

namespace isotrace::core {

// f at one point of the ray, and df/dt there when the test reads it (0 otherwise).
template <class R>
struct Sample {
  R t;
  R f;
  R df;
};

// What a ray cost, counted as it marches: evaluations of f (with or without df/dt, or an
// extension of it over a segment), bracket splits, and uncertain decisions (a leaf kept on the
// suspicion of a tangent root, a step over which a stated Lipschitz bound did not hold).
struct Tally {
  unsigned evals;
  unsigned splits;
  unsigned uncertain;
#if ISOTRACE_HOST_TALLY
  // Of evals, the samples alone (count_sample): on the host only, where the cpu path keeps both
  // in one pass; a kernel counts them by a variant of its own (ISOTRACE_COUNT_SAMPLES_ONLY).
  unsigned samples;
#endif
};

// One sample of the march: f, or f with df/dt, at one point of the ray (march_core.h,
// sample_at). The floor prices it at the program the test samples with
// (compare/harness/counted_work.h), so it is counted apart where the frame asks.
ISOTRACE_HD inline void count_sample(Tally& tally) {
  ++tally.evals;
#if ISOTRACE_HOST_TALLY
  ++tally.samples;
#endif
}

// Evaluations that are not samples: a refiner's, a test's extension of f over a segment, the
// coefficients of the ray's polynomial. A kernel compiled to count the samples alone (the
// counting frame of the floor, ISOTRACE_COUNT_SAMPLES_ONLY) leaves them out; the march itself
// is the same, since no decision reads the tally.
ISOTRACE_HD inline void count_evaluations(Tally& tally, unsigned n) {
#ifdef ISOTRACE_COUNT_SAMPLES_ONLY
  (void)tally;
  (void)n;
#else
  tally.evals += n;
#endif
}

// What a test that keeps nothing keeps.
template <class R>
struct NoState {
  R unused;
};

// The defaults: no state, the plan's fixed step, nothing to check, nothing extra generated.
struct FixedStep {
  static constexpr bool kUsesDerivative = false;
  static constexpr bool kUsesRange = false;
  static constexpr bool kUsesAffine = false;
  static constexpr bool kUsesSlopeRange = false;
  static constexpr bool kUsesRayPoly = false;
  static constexpr bool kFixedStep = true;
  static constexpr bool kNeverMisses = false;

  template <class R>
  using State = NoState<R>;

  template <class R, class S>
  ISOTRACE_HD static void begin(const SceneData<R>&, const S&, int, const Ray<R>&, const Sample<R>&,
                                State<R>& st, Tally&) {
    st.unused = R(0);
  }
  // Any rule's state: a rule with a state of its own may still march at the fixed step, have
  // nothing to check, and refine a bracket across one step as it is.
  template <class R, class S, class St>
  ISOTRACE_HD static R step(const SceneData<R>& sc, const S&, int, const Ray<R>&, const Sample<R>&,
                            R, St&, Tally&) {
    return sc.march.step;
  }
  template <class R, class St>
  ISOTRACE_HD static void check(const SceneData<R>&, int, const Sample<R>&, const Sample<R>&, St&,
                                Tally&) {}
  template <class R, class St>
  ISOTRACE_HD static Bracket<R> widen(const St&, Bracket<R> br) {
    return br;
  }
};

template <IntervalTest TEST>
struct IntervalTestRule;

// `sign`: a root may lie in [a, b] only where f changes sign. Blind to an even number of roots
// inside one step (a grazing ray, a thin sheet), which is what `taylor` is for.
template <>
struct IntervalTestRule<IntervalTest::sign> : FixedStep {
  template <class R, class S>
  ISOTRACE_HD static bool fires(const S&, int, const Ray<R>&, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally&) {
    return sign_change(a.f, b.f);
  }
};

// The Taylor rule: a sign change, or the first-order expansions of f from a and from b, each
// taken to the midpoint m, change sign. That is what catches a near-double root: f > 0 at both
// ends dipping below zero in between, where the slopes at the ends point down into the
// interval. (The third comparison of the design, sign(ta) != sign(tb), is implied by the other
// three.)
template <class R>
ISOTRACE_HD inline bool taylor_fires(const Sample<R>& a, const Sample<R>& b) {
  const R m = R(0.5) * (a.t + b.t);
  const R ta = a.f + a.df * (m - a.t);
  const R tb = b.f + b.df * (m - b.t);
  return sign_change(a.f, b.f) || sign_change(a.f, ta) || sign_change(b.f, tb);
}

// `taylor`: the Taylor rule at the plan's fixed step.
template <>
struct IntervalTestRule<IntervalTest::taylor> : FixedStep {
  static constexpr bool kUsesDerivative = true;

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S&, int, const Ray<R>&, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally&) {
    return taylor_fires(a, b);
  }
};

// `interval`: the interval extension of f over the segment, F([a, b]) = f(o + [a, b] d) op by op
// with outward rounding (range.h). 0 outside F proves that f has no root in [a, b]; so a root
// is never missed, only its neighbourhood searched: the split stack narrows [a, b] to the
// leaves whose F still holds 0. Each extension costs one evaluation in the tally.
template <>
struct IntervalTestRule<IntervalTest::interval> : FixedStep {
  static constexpr bool kUsesRange = true;
  static constexpr bool kNeverMisses = true;

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S& s, int k, const Ray<R>& ray, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally& tally) {
    if (sign_change(a.f, b.f)) return true;
    count_evaluations(tally, 1u);
    return r_contains_zero(s.f_range(k, ray.origin, ray.dir, a.t, b.t));
  }
};

// `affine`: the same with reduced affine arithmetic (affine.h), which keeps the repeated x, y, z
// correlated through t and so bounds f over [a, b] far more tightly than intervals: fewer
// leaves fire, fewer splits. Never misses a root for the same reason as `interval`.
template <>
struct IntervalTestRule<IntervalTest::affine> : FixedStep {
  static constexpr bool kUsesAffine = true;
  static constexpr bool kNeverMisses = true;

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S& s, int k, const Ray<R>& ray, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally& tally) {
    if (sign_change(a.f, b.f)) return true;
    count_evaluations(tally, 1u);
    return a_contains_zero(s.f_affine(k, ray.origin, ray.dir, a.t, b.t));
  }
};

// `lipschitz`: steps that cannot pass the first root.
//   With a stated bound L on |grad f| (the surface's `lipschitz`), sphere tracing (Hart,
//   "Sphere tracing", The Visual Computer 12, 1996): no root lies closer than |f(a)| / L, so the
//   step is that distance. A step over which f changed by more than L times its length breaks
//   the promise: it is counted as uncertain, so a bound stated too small shows in the counts
//   rather than as silently missing pixels.
//   Without one, segment tracing (Galin et al., "Segment tracing using local Lipschitz
//   bounds", Computer Graphics Forum 39(2), 2020): over a candidate segment [a, a + delta] the
//   interval extension of df/dt bounds the slope by lambda, the step is min(delta, |f(a)| /
//   lambda), and the next candidate is twice the step taken (their kappa = 2).
//   Where the slope has no finite bound over the segment (a pole, an undefined operation),
//   the step is the plan's fixed one and is counted as uncertain: nothing was proved over it.
//   Either way the step is at least the tolerance, so that a march that creeps towards a
//   root crosses it, and a sign change across a step is the bracket.
//   That bracket is refined from the anchor: the last sample a long step (16 tolerances or
//   more) was taken from, which has f's sign at the bracket's near end. Near the surface the
//   steps shrink to the tolerance and |f| to its rounding noise, where no refinement can show
//   f falling (the validity check, march_core.h): a grazing ray's genuine root would be judged
//   invalid. From the anchor |f| starts well above the noise, as it does for a fixed step.
template <>
struct IntervalTestRule<IntervalTest::lipschitz> : FixedStep {
  static constexpr bool kUsesSlopeRange = true;
  static constexpr bool kFixedStep = false;

  template <class R>
  struct State {
    R delta;     // segment tracing: the next candidate segment's length
    R anchor_t;  // the last sample a long step was taken from
    R anchor_f;
  };

  template <class R, class S>
  ISOTRACE_HD static void begin(const SceneData<R>& sc, const S&, int, const Ray<R>&,
                                const Sample<R>& a, State<R>& st, Tally&) {
    st.delta = sc.march.step;
    st.anchor_t = a.t;
    st.anchor_f = a.f;
  }

  template <class R, class S>
  ISOTRACE_HD static R step(const SceneData<R>& sc, const S& s, int k, const Ray<R>& ray,
                            const Sample<R>& a, R t_end, State<R>& st, Tally& tally) {
    const R h = distance_step(sc, s, k, ray, a, t_end, st, tally);
    if (h >= R(16) * sc.march.tolerance) {
      st.anchor_t = a.t;
      st.anchor_f = a.f;
    }
    return h;
  }

  template <class R, class S>
  ISOTRACE_HD static R distance_step(const SceneData<R>& sc, const S& s, int k, const Ray<R>& ray,
                                     const Sample<R>& a, R t_end, State<R>& st, Tally& tally) {
    const R floor_step = sc.march.tolerance;
    const R distance = core_abs(a.f);
    if (is_nan(distance)) return sc.march.step;  // f undefined here: no bound to step by
    const R bound = sc.surfaces[k].lipschitz;
    if (bound > R(0)) return core_max(distance / bound, floor_step);
    const R segment = core_min(st.delta, t_end - a.t);
    count_evaluations(tally, 1u);
    const Range<R> slope = s.f_slope_range(k, ray.origin, ray.dir, a.t, a.t + segment);
    const R lambda = core_max(core_abs(slope.lo), core_abs(slope.hi));
    if (is_nan(slope.lo) || is_nan(slope.hi) || lambda == infinity<R>()) {
      ++tally.uncertain;
      st.delta = sc.march.step;
      return sc.march.step;
    }
    const R h =
        core_max(lambda > R(0) ? core_min(segment, distance / lambda) : segment, floor_step);
    st.delta = R(2) * h;
    return h;
  }

  // [anchor, b] when the anchor has the sign of the near end (a NaN between them may have
  // hidden a change), else the step's own bracket.
  template <class R>
  ISOTRACE_HD static Bracket<R> widen(const State<R>& st, Bracket<R> br) {
    if (st.anchor_t < br.lo && sign_change(st.anchor_f, br.f_hi) &&
        !sign_change(st.anchor_f, br.f_lo))
      return Bracket<R>{st.anchor_t, br.hi, st.anchor_f, br.f_hi};
    return br;
  }

  template <class R>
  ISOTRACE_HD static void check(const SceneData<R>& sc, int k, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally& tally) {
    const R bound = sc.surfaces[k].lipschitz;
    if (!(bound > R(0))) return;
    // A slack of 1e-3 relative and 1e-6 absolute for f's own rounding.
    const R allowed = bound * (b.t - a.t) * R(1.001) + R(1e-6) * (R(1) + core_abs(a.f));
    if (core_abs(b.f - a.f) > allowed) ++tally.uncertain;
  }

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S&, int, const Ray<R>&, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally&) {
    return sign_change(a.f, b.f);
  }
};

// `amp`: adaptive marching points, after Singh and Narayanan, "Real-time ray tracing of implicit
// surfaces on the GPU" (IEEE TVCG 16(2), 2010), whose abstract says the sampling step is
// adapted "based on a proximity measure and a horizon measure", with the sign or the Taylor test
// at each step. The paper's formulas could not be recovered here (only its abstract), so this
// is the variant built, with the Taylor test:
//   proximity  the first-order distance to a root, |f(a)| / |df/dt(a)|, against the base step:
//              far from the surface the step grows, near it the step shrinks;
//   horizon    the distance travelled past the entry into the bounds against the base step: a
//              ray that has marched far into the bounds without meeting the surface is heading
//              for its far side, where the step may grow;
//   step       base * clamp(proximity, 1/4, 2) * clamp(1 + horizon / 16, 1, 2), within
//              [base / 4, 2 base].
template <>
struct IntervalTestRule<IntervalTest::amp> : FixedStep {
  static constexpr bool kUsesDerivative = true;
  static constexpr bool kFixedStep = false;

  template <class R>
  struct State {
    R t_entry;  // where the march entered the bounds
  };

  template <class R, class S>
  ISOTRACE_HD static void begin(const SceneData<R>&, const S&, int, const Ray<R>&,
                                const Sample<R>& a, State<R>& st, Tally&) {
    st.t_entry = a.t;
  }

  template <class R, class S>
  ISOTRACE_HD static R step(const SceneData<R>& sc, const S&, int, const Ray<R>&,
                            const Sample<R>& a, R, State<R>& st, Tally&) {
    const R base = sc.march.step;
    R proximity = R(1);
    const R slope = core_abs(a.df);
    if (slope > R(0) && !is_nan(a.f)) proximity = core_abs(a.f) / (slope * base);
    proximity = core_clamp(proximity, R(0.25), R(2));
    const R horizon = core_clamp(R(1) + (a.t - st.t_entry) / (R(16) * base), R(1), R(2));
    return core_clamp(base * proximity * horizon, R(0.25) * base, R(2) * base);
  }

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S&, int, const Ray<R>&, const Sample<R>& a,
                                const Sample<R>& b, State<R>&, Tally&) {
    return taylor_fires(a, b);
  }
};

// `descartes`, for surfaces whose f is a polynomial in x, y, z (the plan refuses others): the
// ray's polynomial p(t) = f(o + t d) is evaluated once per ray and surface, at the march's entry
// into the bounds (its coefficients generated per surface, ray_poly.h), and Descartes' rule of
// signs on each step's [a, b] (ray_poly.h) proves it root-free or lets it be split, as
// `interval` does. The steps are the plan's; the state is the polynomial. The coefficients
// cost one evaluation, each interval's count another.
template <>
struct IntervalTestRule<IntervalTest::descartes> : FixedStep {
  static constexpr bool kUsesRayPoly = true;
  static constexpr bool kFixedStep = false;  // a state and a begin of its own; the plan's steps
  static constexpr bool kNeverMisses = true;

  template <class R>
  using State = RayPoly<R>;

  template <class R, class S>
  ISOTRACE_HD static void begin(const SceneData<R>&, const S& s, int k, const Ray<R>& ray,
                                const Sample<R>& a, State<R>& st, Tally& tally) {
    // Coefficients in t - a.t, from the entry point: t and the shifts stay small.
    s.ray_poly(k, ray.origin + a.t * ray.dir, ray.dir, st);
    st.t0 = a.t;
    count_evaluations(tally, 1u);
  }

  template <class R, class S>
  ISOTRACE_HD static bool fires(const S&, int, const Ray<R>&, const Sample<R>& a,
                                const Sample<R>& b, State<R>& st, Tally& tally) {
    if (sign_change(a.f, b.f)) return true;
    count_evaluations(tally, 1u);
    return descartes_may_have_root(st, a.t - st.t0, b.t - st.t0);
  }
};

}  // namespace isotrace::core

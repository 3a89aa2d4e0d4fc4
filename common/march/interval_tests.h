// The interval tests of methods.h, one specialisation each. A test looks at the two ends of an
// interval [a, b] of the ray and says whether a root may lie inside. It is a compile-time choice
// (a template argument of the marcher), so a kernel built for one test contains no code of the
// others, and a sign-test kernel never evaluates df/dt at all.
//
// To add a test: a row in ISOTRACE_INTERVAL_TESTS (methods.h) and one specialisation here.
#pragma once

#include "common/march/core_math.h"
#include "common/march/methods.h"

namespace isotrace::core {

// f at one point of the ray, and df/dt there when the test reads it (0 otherwise).
template <class R>
struct Sample {
  R t;
  R f;
  R df;
};

template <IntervalTest TEST>
struct IntervalTestRule;

// `sign`: a root may lie in [a, b] only where f changes sign. Blind to an even number of roots
// inside one step (a grazing ray, a thin sheet), which is what `taylor` is for.
template <>
struct IntervalTestRule<IntervalTest::sign> {
  static constexpr bool kUsesDerivative = false;

  template <class R>
  ISOTRACE_HD static bool fires(const Sample<R>& a, const Sample<R>& b) {
    return sign_change(a.f, b.f);
  }
};

// `taylor`: a sign change, or the first-order expansions of f from a and from b, each taken to
// the midpoint m, change sign. That is what catches a near-double root: f > 0 at both ends
// dipping below zero in between, where the slopes at the ends point down into the interval.
// (The third comparison of the design, sign(ta) != sign(tb), is implied by the other three.)
template <>
struct IntervalTestRule<IntervalTest::taylor> {
  static constexpr bool kUsesDerivative = true;

  template <class R>
  ISOTRACE_HD static bool fires(const Sample<R>& a, const Sample<R>& b) {
    const R m = R(0.5) * (a.t + b.t);
    const R ta = a.f + a.df * (m - a.t);
    const R tb = b.f + b.df * (m - b.t);
    return sign_change(a.f, b.f) || sign_change(a.f, ta) || sign_change(b.f, tb);
  }
};

}  // namespace isotrace::core

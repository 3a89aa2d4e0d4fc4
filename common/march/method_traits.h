// What each interval test (and refiner) reads, as run-time values for the host: the code generator,
// the plan and the reports ask which parts of a program a plan needs. Read off the rules themselves
// (interval_tests.h), so a new test's properties are stated once, in its rule.
#pragma once

#include "common/march/interval_tests.h"

namespace isotrace {

struct TestTraits {
  bool uses_derivative;   // samples carry df/dt: f_dfdt is generated
  bool uses_range;        // the interval extension f_range is generated
  bool uses_affine;       // the affine extension f_affine is generated
  bool uses_slope_range;  // the interval extension of df/dt, f_slope_range, is generated
  bool uses_ray_poly;     // f along the ray as a polynomial in t, ray_poly, is generated
  bool fixed_step;        // every step is the plan's fixed one (FixedStep's begin, step, check)
  bool never_misses;      // leaves at the split depth are searched and counted as uncertain
};

inline TestTraits traits_of(IntervalTest test) {
  switch (test) {
#define ISOTRACE_TEST_TRAITS(name)                                                 \
  case IntervalTest::name:                                                         \
    return TestTraits{core::IntervalTestRule<IntervalTest::name>::kUsesDerivative, \
                      core::IntervalTestRule<IntervalTest::name>::kUsesRange,      \
                      core::IntervalTestRule<IntervalTest::name>::kUsesAffine,     \
                      core::IntervalTestRule<IntervalTest::name>::kUsesSlopeRange, \
                      core::IntervalTestRule<IntervalTest::name>::kUsesRayPoly,    \
                      core::IntervalTestRule<IntervalTest::name>::kFixedStep,      \
                      core::IntervalTestRule<IntervalTest::name>::kNeverMisses};
    ISOTRACE_INTERVAL_TESTS(ISOTRACE_TEST_TRAITS)
#undef ISOTRACE_TEST_TRAITS
  }
  return TestTraits{false, false, false, false, false, true, false};
}

// Whether a refiner reads df/dt along the ray (newton), read off its rule (refiners.h): its
// program generates the surfaces' f_dfdt even where the interval test reads f alone.
inline bool refiner_uses_derivative(Refiner refine) {
  switch (refine) {
#define ISOTRACE_REFINER_TRAITS(name) \
  case Refiner::name:                 \
    return core::RefinerRule<Refiner::name>::kUsesDerivative;
    ISOTRACE_REFINERS(ISOTRACE_REFINER_TRAITS)
#undef ISOTRACE_REFINER_TRAITS
  }
  return false;
}

}  // namespace isotrace

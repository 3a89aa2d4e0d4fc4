// The pairs of interval test and refiner the twin tests check each scene with
// (tests/codegen/glsl_twin_on_host_test.cpp, tests/glsl/twin_test.cpp): bisection and ridders
// with every test, the other refiners with sign and taylor. A refiner's template is spliced the
// same way whatever the test; those two are the two ways it can be: samples without the slope
// (newton's f_dfdt then comes from the refiner alone) and with it. Every pair on every scene
// would be 35 programs a scene, too many for CI's two cores.
#pragma once

#include "common/march/methods.h"

namespace isotrace::test_support {

inline bool twinned_pair(IntervalTest test, Refiner refine) {
  return refine == Refiner::bisection || refine == Refiner::ridders || test == IntervalTest::sign ||
         test == IntervalTest::taylor;
}

}  // namespace isotrace::test_support

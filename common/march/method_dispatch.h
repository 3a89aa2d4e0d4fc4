// Host-side dispatch from the run-time choice of interval test and refiner (a Plan's
// MarchOptions) to the compile-time template arguments of the marching core. The switch is
// generated from the tables in methods.h, so a new method is dispatched without touching this.
#pragma once

#include <stdexcept>

#include "common/march/methods.h"

namespace isotrace {

template <IntervalTest TEST, class Fn>
decltype(auto) with_refiner(Refiner refine, Fn& fn) {
  switch (refine) {
#define ISOTRACE_REFINER_CASE(name) \
  case Refiner::name:               \
    return fn.template operator()<TEST, Refiner::name>();
    ISOTRACE_REFINERS(ISOTRACE_REFINER_CASE)
#undef ISOTRACE_REFINER_CASE
  }
  throw std::logic_error("refiner outside the ISOTRACE_REFINERS table");
}

// Calls fn.template operator()<TEST, REFINE>() for the given pair: pass a C++20 template lambda
//   with_methods(test, refine, [&]<IntervalTest T, Refiner F>() { ... });
template <class Fn>
decltype(auto) with_methods(IntervalTest test, Refiner refine, Fn&& fn) {
  switch (test) {
#define ISOTRACE_TEST_CASE(name) \
  case IntervalTest::name:       \
    return with_refiner<IntervalTest::name>(refine, fn);
    ISOTRACE_INTERVAL_TESTS(ISOTRACE_TEST_CASE)
#undef ISOTRACE_TEST_CASE
  }
  throw std::logic_error("interval test outside the ISOTRACE_INTERVAL_TESTS table");
}

}  // namespace isotrace

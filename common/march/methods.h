// The interval tests and root refiners, one table each. A new method is a new row here plus
// its body in march_core.h and in the GLSL template; every consumer (scene loader, CLI,
// emitters, reports) reads the names from these tables.
//
// Self-contained on purpose: this header is also handed to NVRTC as a string.
#pragma once

#define ISOTRACE_INTERVAL_TESTS(X) \
  X(sign)                          \
  X(taylor)                        \
  X(interval)                      \
  X(affine)                        \
  X(lipschitz)                     \
  X(amp)                           \
  X(descartes)

#define ISOTRACE_REFINERS(X) \
  X(bisection)               \
  X(ridders)                 \
  X(illinois)                \
  X(newton)                  \
  X(brent)

namespace isotrace {

enum class IntervalTest : int {
#define ISOTRACE_ENUM_ROW(name) name,
  ISOTRACE_INTERVAL_TESTS(ISOTRACE_ENUM_ROW)
};

enum class Refiner : int {
  ISOTRACE_REFINERS(ISOTRACE_ENUM_ROW)
#undef ISOTRACE_ENUM_ROW
};

}  // namespace isotrace

// Outward rounding without touching the FPU's rounding mode.
//
// Every bound is computed in the default round-to-nearest mode and then moved outward by a whole
// number of ulps. Changing the rounding mode (fesetround) would be tighter, but compilers fold
// and reorder floating-point code as if the mode never changed, and the libm functions are not
// specified under directed rounding at all; stepping bounds by ulps is valid whatever the
// compiler does with the expression that produced them. For + - * / and sqrt, directed.h does
// better: it computes the exact rounding error and steps only when, and where, it is needed.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace isotrace::interval {

// Ulps each computed bound is moved outward, by kind of operation.
//
// + - * / and sqrt are correctly rounded by IEEE 754: the result is within half an ulp of the
// exact value, so one ulp outward encloses it.
inline constexpr int kArithmeticUlps = 1;
// The libm functions (sin cos tan asin acos atan atan2 exp log pow) are not correctly rounded.
// glibc documents their largest known errors on x86_64 and aarch64 as 1 to 2 ulps ("Known
// Maximum Errors in Math Functions" in its manual); other C libraries document up to 3. We
// assume 4: twice glibc's worst figure, which also covers a libm this build may be linked with
// that is a little worse than glibc. The cost is a slightly wider interval, never a wrong one,
// for any libm within that bound.
inline constexpr int kLibmUlps = 4;

// The next double above x. +inf and NaN stay; both zeros go to the smallest subnormal.
inline double next_up(double x) {
  if (x != x || x == std::numeric_limits<double>::infinity()) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  // For IEEE doubles, stepping the bit pattern by one steps the magnitude by one ulp.
  return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
}

// The next double below x. -inf and NaN stay.
inline double next_down(double x) {
  return -next_up(-x);
}

inline double down(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = next_down(x);
  return x;
}

inline double up(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = next_up(x);
  return x;
}

}  // namespace isotrace::interval

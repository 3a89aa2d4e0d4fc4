// Where the marching core runs, and the few math functions it needs.
//
// The marching core is one source for two machines (after pbrt-v4): the host compiler
// builds it for the cpu path and NVRTC receives it as a string for the CUDA kernel. NVRTC has no
// standard headers, so this file includes nothing: the host side maps the functions below to
// GCC/Clang builtins (no <cmath>), the device side to CUDA's built-in math functions.
#pragma once

#if defined(__CUDACC__) || defined(__CUDACC_RTC__)
#define ISOTRACE_HD __host__ __device__
// Unrolls a loop whose bound is a compile-time constant (the scene's surfaces: march_core.h,
// SceneShape); the host compiler decides for itself.
#define ISOTRACE_UNROLL _Pragma("unroll")
// A kernel's tally holds what it writes, nothing more (interval_tests.h, Tally).
#define ISOTRACE_HOST_TALLY 0
#else
#define ISOTRACE_HD
#define ISOTRACE_UNROLL
#define ISOTRACE_HOST_TALLY 1
#endif

namespace isotrace::core {

// One overload per precision, so templated code calls core_sqrt(x) for either R. The names
// carry a prefix on purpose: a kernel that says `using namespace isotrace::core` and calls
// sqrt(x) must still get CUDA's ::sqrt without an ambiguous overload (seen with nvcc, whose
// math_functions.hpp calls sqrt unqualified).
#if defined(__CUDA_ARCH__)
// --cuda-libm (docs/cuda-kernel.md "Out-of-line libm"): CUDA's precise functions are inlined at
// every call, and sin, cos and tan bring Payne-Hanek's argument reduction each: a scene of many
// calls makes a kernel larger than the instruction caches (ripples-8: 214 KB at fmad, stalled on
// instruction fetch on an H200). ISOTRACE_OUTLINE_LIBM, which the cuda path defines for
// `--cuda-libm outline`, makes each of the large ones (sin, cos, tan, sincos, pow, atan2: 100 to
// 150 SASS instructions inlined, sm_90) one out-of-line copy that every call site calls. exp, log,
// atan, asin and acos (10 to 30) stay inline: a call costs more than their body (blobby-75, 75
// exponentials an evaluation, ran 1.4x slower with expf called on an H100). Fast math needs
// neither: its functions are a few SFU instructions.
#if defined(ISOTRACE_OUTLINE_LIBM)
#define ISOTRACE_LIBM_FN ISOTRACE_HD __noinline__
#else
#define ISOTRACE_LIBM_FN ISOTRACE_HD inline
#endif
#define ISOTRACE_CORE_FN1(name, f, d)        \
  ISOTRACE_HD inline float name(float x) {   \
    return f(x);                             \
  }                                          \
  ISOTRACE_HD inline double name(double x) { \
    return d(x);                             \
  }
#define ISOTRACE_LIBM_FN1(name, f, d)      \
  ISOTRACE_LIBM_FN float name(float x) {   \
    return f(x);                           \
  }                                        \
  ISOTRACE_LIBM_FN double name(double x) { \
    return d(x);                           \
  }
#else
#define ISOTRACE_CORE_FN1(name, f, d)        \
  ISOTRACE_HD inline float name(float x) {   \
    return __builtin_##f(x);                 \
  }                                          \
  ISOTRACE_HD inline double name(double x) { \
    return __builtin_##d(x);                 \
  }
#define ISOTRACE_LIBM_FN1 ISOTRACE_CORE_FN1
#endif
// The elementary functions the interval arithmetic of range.h and the generated cuda programs
// need, in either precision; ISOTRACE_LIBM_FN1 marks those --cuda-libm outline calls.
ISOTRACE_CORE_FN1(core_floor, floorf, floor)
ISOTRACE_CORE_FN1(core_ceil, ceilf, ceil)
ISOTRACE_CORE_FN1(core_exp, expf, exp)
ISOTRACE_CORE_FN1(core_log, logf, log)
ISOTRACE_LIBM_FN1(core_sin, sinf, sin)
ISOTRACE_LIBM_FN1(core_cos, cosf, cos)
ISOTRACE_LIBM_FN1(core_tan, tanf, tan)
ISOTRACE_CORE_FN1(core_asin, asinf, asin)
ISOTRACE_CORE_FN1(core_acos, acosf, acos)
ISOTRACE_CORE_FN1(core_atan, atanf, atan)
#undef ISOTRACE_CORE_FN1
#undef ISOTRACE_LIBM_FN1

#if defined(__CUDA_ARCH__)
ISOTRACE_LIBM_FN float core_atan2(float y, float x) {
  return atan2f(y, x);
}
ISOTRACE_LIBM_FN double core_atan2(double y, double x) {
  return ::atan2(y, x);
}
// sin and cos of one argument, reduced once (the generated cuda programs call it where an
// expression takes both: expr::sincos_partners).
ISOTRACE_LIBM_FN void core_sincos(float x, float* s, float* c) {
  sincosf(x, s, c);
}
ISOTRACE_LIBM_FN void core_sincos(double x, double* s, double* c) {
  ::sincos(x, s, c);
}
// A float's bit pattern and back (for stepping a bound by one ulp).
ISOTRACE_HD inline int float_bits(float x) {
  return __float_as_int(x);
}
ISOTRACE_HD inline float bits_float(int b) {
  return __int_as_float(b);
}
ISOTRACE_HD inline long long double_bits(double x) {
  return __double_as_longlong(x);
}
ISOTRACE_HD inline double bits_double(long long b) {
  return __longlong_as_double(b);
}
#else
ISOTRACE_HD inline float core_atan2(float y, float x) {
  return __builtin_atan2f(y, x);
}
ISOTRACE_HD inline double core_atan2(double y, double x) {
  return __builtin_atan2(y, x);
}
// The host's sincos: the two calls, which GCC merges into one (the emulated kernel, a test).
ISOTRACE_HD inline void core_sincos(float x, float* s, float* c) {
  *s = __builtin_sinf(x);
  *c = __builtin_cosf(x);
}
ISOTRACE_HD inline void core_sincos(double x, double* s, double* c) {
  *s = __builtin_sin(x);
  *c = __builtin_cos(x);
}
ISOTRACE_HD inline int float_bits(float x) {
  return __builtin_bit_cast(int, x);
}
ISOTRACE_HD inline float bits_float(int b) {
  return __builtin_bit_cast(float, b);
}
ISOTRACE_HD inline long long double_bits(double x) {
  return __builtin_bit_cast(long long, x);
}
ISOTRACE_HD inline double bits_double(long long b) {
  return __builtin_bit_cast(double, b);
}
#endif

#if defined(__CUDA_ARCH__)
ISOTRACE_HD inline float core_sqrt(float x) {
  return sqrtf(x);
}
ISOTRACE_HD inline double core_sqrt(double x) {
  return ::sqrt(x);
}
ISOTRACE_HD inline float core_abs(float x) {
  return fabsf(x);
}
ISOTRACE_HD inline double core_abs(double x) {
  return ::fabs(x);
}
ISOTRACE_LIBM_FN float core_pow(float x, float y) {
  return powf(x, y);
}
ISOTRACE_LIBM_FN double core_pow(double x, double y) {
  return ::pow(x, y);
}
#else
ISOTRACE_HD inline float core_sqrt(float x) {
  return __builtin_sqrtf(x);
}
ISOTRACE_HD inline double core_sqrt(double x) {
  return __builtin_sqrt(x);
}
ISOTRACE_HD inline float core_abs(float x) {
  return __builtin_fabsf(x);
}
ISOTRACE_HD inline double core_abs(double x) {
  return __builtin_fabs(x);
}
ISOTRACE_HD inline float core_pow(float x, float y) {
  return __builtin_powf(x, y);
}
ISOTRACE_HD inline double core_pow(double x, double y) {
  return __builtin_pow(x, y);
}
#endif

// +infinity without <limits>: 1/0 is exact in IEEE arithmetic and folds to a constant.
template <class R>
ISOTRACE_HD inline R infinity() {
  return R(1) / R(0);
}

// NaN is the one value unequal to itself. Written out because isnan is not available without
// headers on every compiler, and because the GLSL template mirrors it literally.
template <class R>
ISOTRACE_HD inline bool is_nan(R x) {
  return x != x;
}

template <class R>
ISOTRACE_HD inline R core_min(R a, R b) {
  return b < a ? b : a;
}

template <class R>
ISOTRACE_HD inline R core_max(R a, R b) {
  return a < b ? b : a;
}

template <class R>
ISOTRACE_HD inline R core_clamp(R x, R lo, R hi) {
  return core_min(core_max(x, lo), hi);
}

// The sign convention of every bracket: a value is "negative" or it is not. Zero and NaN count
// as not negative, so a sign change means one end strictly below zero and the other not.
template <class R>
ISOTRACE_HD inline bool negative(R x) {
  return x < R(0);
}

template <class R>
ISOTRACE_HD inline bool sign_change(R fa, R fb) {
  return negative(fa) != negative(fb);
}

}  // namespace isotrace::core

// Where the marching core runs, and the few math functions it needs.
//
// The marching core is one source for two machines (STYLE.md, after pbrt-v4): the host compiler
// builds it for the cpu path and NVRTC receives it as a string for the CUDA kernel. NVRTC has no
// standard headers, so this file includes nothing: the host side maps the functions below to
// GCC/Clang builtins (no <cmath>), the device side to CUDA's built-in math functions.
#pragma once

#if defined(__CUDACC__) || defined(__CUDACC_RTC__)
#define ISOTRACE_HD __host__ __device__
#else
#define ISOTRACE_HD
#endif

namespace isotrace::core {

// One overload per precision, so templated code calls core::sqrt(x) for either R.
#if defined(__CUDA_ARCH__)
ISOTRACE_HD inline float sqrt(float x) {
  return sqrtf(x);
}
ISOTRACE_HD inline double sqrt(double x) {
  return ::sqrt(x);
}
ISOTRACE_HD inline float abs(float x) {
  return fabsf(x);
}
ISOTRACE_HD inline double abs(double x) {
  return ::fabs(x);
}
ISOTRACE_HD inline float pow(float x, float y) {
  return powf(x, y);
}
ISOTRACE_HD inline double pow(double x, double y) {
  return ::pow(x, y);
}
#else
ISOTRACE_HD inline float sqrt(float x) {
  return __builtin_sqrtf(x);
}
ISOTRACE_HD inline double sqrt(double x) {
  return __builtin_sqrt(x);
}
ISOTRACE_HD inline float abs(float x) {
  return __builtin_fabsf(x);
}
ISOTRACE_HD inline double abs(double x) {
  return __builtin_fabs(x);
}
ISOTRACE_HD inline float pow(float x, float y) {
  return __builtin_powf(x, y);
}
ISOTRACE_HD inline double pow(double x, double y) {
  return __builtin_pow(x, y);
}
#endif

// +infinity without <limits>: 1/0 is exact IEEE arithmetic and folds to a constant; the
// volatile-free division is fine because both operands are literals of type R.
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
ISOTRACE_HD inline R min(R a, R b) {
  return b < a ? b : a;
}

template <class R>
ISOTRACE_HD inline R max(R a, R b) {
  return a < b ? b : a;
}

template <class R>
ISOTRACE_HD inline R clamp(R x, R lo, R hi) {
  return min(max(x, lo), hi);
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
